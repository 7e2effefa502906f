id: syn-4358
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_B, length: 0.15898985733871482, volume: 0.07025998731769183,
  height: 0.791913214990138}
- {id: 1, label: HEAD, length: 0.07177618801652895, volume: 0.11261889663918832, height: 0.9230769230769229}
- {id: 2, label: LEG_B, length: 0.20830111106965404, volume: 0.14267596702599872,
  height: 0.2128879892037786}
- {id: 3, label: BODY, length: 0.030112204266563608, volume: 0.037032339885859224,
  height: 0.8205128205128205}
- {id: 4, label: BODY_LEGS, length: 0.15287474529161493, volume: 0.39124920735573876,
  height: 0.6217948717948717}
- {id: 5, label: LEG_A, length: 0.21230210074183337, volume: 0.1483830057070387, height: 0.21968121968121967}
- {id: 6, label: ARM_A, length: 0.16564379327509016, volume: 0.09778059606848447,
  height: 0.7042124542124542}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
