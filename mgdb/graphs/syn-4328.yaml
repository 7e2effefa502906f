id: syn-4328
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 870
nodes:
- {id: 0, label: LEG_A, length: 0.21735886825973008, volume: 0.21721734641197726,
  height: 0.3038288288288289}
- {id: 1, label: LEG_B, length: 0.030671141124034264, volume: 0.011099638616417138,
  height: 0.011711711711711707}
- {id: 2, label: UNLABELED, length: 0.0396419007323157, volume: 0.008905524006195147,
  height: 0.024024024024024024}
- {id: 3, label: ARM_A, length: 0.11330531353704404, volume: 0.08660299432111512,
  height: 0.6472972972972972}
- {id: 4, label: LEG_A, length: 0.2189015375250688, volume: 0.2234124935467217, height: 0.3105798105798105}
- {id: 5, label: LOWBODY, length: 0.05531599004382367, volume: 0.11060918946824985,
  height: 0.6283783783783784}
- {id: 6, label: BODY, length: 0.041791745017282333, volume: 0.07150232318017552,
  height: 0.7370495495495496}
- {id: 7, label: HEAD_UPARM, length: 0.08978948790630976, volume: 0.16300980898296333,
  height: 0.8980855855855856}
- {id: 8, label: LEG_B, length: 0.026772404843955207, volume: 0.012777490965410428,
  height: 0.033333333333333326}
- {id: 9, label: ARM_B, length: 0.16645161101043618, volume: 0.09486319050077438,
  height: 0.6753539253539254}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 8]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 8]
- [5, 6]
- [6, 7]
- [6, 9]
- [7, 9]
