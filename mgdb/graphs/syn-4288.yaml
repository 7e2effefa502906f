id: syn-4288
topology: ARM*2+BODY+BODY_UPARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_B, length: 0.1558333876001108, volume: 0.08336625839589094, height: 0.5788576300085252}
- {id: 1, label: HEAD_UPARM, length: 0.08583329527972043, volume: 0.1580403002765705,
  height: 0.9113876319758671}
- {id: 2, label: BODY_UPARM, length: 0.06466478308687536, volume: 0.12392993546687738,
  height: 0.75}
- {id: 3, label: LEG_B, length: 0.25084469681524346, volume: 0.24140655867246144,
  height: 0.29662840746054514}
- {id: 4, label: BODY, length: 0.042538281880429935, volume: 0.09021467140787566,
  height: 0.6330532212885154}
- {id: 5, label: LEG_A, length: 0.2664789501474929, volume: 0.21585671012774924, height: 0.28112175102599174}
- {id: 6, label: ARM_A, length: 0.13380660519012705, volume: 0.08718556565257474,
  height: 0.747549019607843}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
