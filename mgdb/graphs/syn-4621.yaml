id: syn-4621
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4245
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4245
nodes:
- {id: 0, label: UNLABELED, length: 0.027494716492839567, volume: 0.0012563742517182766,
  height: 0.585}
- {id: 1, label: UNLABELED, length: 0.020986698297699877, volume: 0.0011085655162220087,
  height: 0.58125}
- {id: 2, label: ARM_A, length: 0.14543198086330328, volume: 0.0764910206193186, height: 0.711231884057971}
- {id: 3, label: LEG_A, length: 0.2853054917735154, volume: 0.23560712438105094, height: 0.25833333333333336}
- {id: 4, label: BODY_ARM, length: 0.1114089785053342, volume: 0.258813095853965,
  height: 0.6629385964912281}
- {id: 5, label: LEG_B, length: 0.044898684019961325, volume: 0.014706969181878651,
  height: 0.375}
- {id: 6, label: LEG_A, length: 0.06453920489975311, volume: 0.12297686793289485,
  height: 0.48125000000000007}
- {id: 7, label: LEG_B, length: 0.19417759167862217, volume: 0.09903185278249946,
  height: 0.19583333333333333}
- {id: 8, label: HEAD_UPARM, length: 0.10575665346897109, volume: 0.19000812948045231,
  height: 0.8935185185185187}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 8]
- [3, 4]
- [3, 6]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
