id: syn-3957
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3480
nodes:
- {id: 0, label: ARM_B, length: 0.15743606415149672, volume: 0.08285862247540135,
  height: 0.6625258799171843}
- {id: 1, label: LEG_B, length: 0.2504310066289647, volume: 0.1632573795960642, height: 0.22379945635759582}
- {id: 2, label: LOWBODY, length: 0.12497715422535181, volume: 0.27705851890212324,
  height: 0.6298701298701298}
- {id: 3, label: BODY, length: 0.02545454030462179, volume: 0.027964785085447953,
  height: 0.7867965367965368}
- {id: 4, label: HEAD_UPARM, length: 0.08765363939730789, volume: 0.16778871051268773,
  height: 0.9085137085137084}
- {id: 5, label: LEG_A, length: 0.24475772873399876, volume: 0.17361470740548937,
  height: 0.2552973342447027}
- {id: 6, label: ARM_A, length: 0.10928986655825833, volume: 0.10745727602278611,
  height: 0.6796536796536797}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
