id: syn-4581
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1095
nodes:
- {id: 0, label: ARM_A, length: 0.1650934450932359, volume: 0.09789247311827957, height: 0.579575596816976}
- {id: 1, label: HEAD, length: 0.08664633901291924, volume: 0.13255913978494627, height: 0.7643678160919539}
- {id: 2, label: UNLABELED, length: 0.013222045608445155, volume: 0.008430107526881721,
  height: 0.6704980842911876}
- {id: 3, label: BODY_LEGS, length: 0.1479828589998371, volume: 0.35664516129032264,
  height: 0.5229885057471264}
- {id: 4, label: ARM_B, length: 0.20751385021263596, volume: 0.11260215053763444,
  height: 0.832406377456433}
- {id: 5, label: LEG_A, length: 0.1847957185312448, volume: 0.149247311827957, height: 0.18965517241379312}
- {id: 6, label: LEG_B, length: 0.19474574254168187, volume: 0.14262365591397852,
  height: 0.18965517241379312}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
