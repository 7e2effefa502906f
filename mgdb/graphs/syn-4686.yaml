id: syn-4686
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1005
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1005
nodes:
- {id: 0, label: ARM_A, length: 0.09894028809883697, volume: 0.09538261435074788,
  height: 0.6181372549019607}
- {id: 1, label: LEG_A, length: 0.05135986412298544, volume: 0.033311655466435434,
  height: 0.4625}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.10249306348775743, volume: 0.18953681624394825,
  height: 0.8812500000000002}
- {id: 3, label: LEG_B, length: 0.22376239242089466, volume: 0.17848110412602067,
  height: 0.2511627906976744}
- {id: 4, label: BODY, length: 0.038952251103612875, volume: 0.05809668328636462,
  height: 0.7182291666666666}
- {id: 5, label: ARM_B, length: 0.16173486278620455, volume: 0.10174145530746441,
  height: 0.6966346153846155}
- {id: 6, label: UNLABELED, length: 0.014734876447760304, volume: 0.006792398294674471,
  height: 0.525}
- {id: 7, label: LOWBODY, length: 0.05562460867819722, volume: 0.11424235855191849,
  height: 0.6007575757575758}
- {id: 8, label: LEG_A, length: 0.2523977928537505, volume: 0.22241491437242575, height: 0.24132653061224496}
edges:
- [0, 4]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [6, 7]
- [6, 8]
- [7, 8]
