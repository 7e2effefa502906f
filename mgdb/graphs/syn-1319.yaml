id: syn-1319
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.0234895453460919, volume: 0.001104514703851995,
  height: 0.6678240740740741}
- {id: 1, label: ARM_B, length: 0.15256815740984847, volume: 0.07759215794560265,
  height: 0.7909807956104252}
- {id: 2, label: BODY, length: 0.01534220148409935, volume: 0.01836255695153942, height: 0.7762345679012346}
- {id: 3, label: HEAD, length: 0.08133402367319183, volume: 0.11666436559436698, height: 0.8958333333333333}
- {id: 4, label: LEG_B, length: 0.21485637859094214, volume: 0.20543973491647108,
  height: 0.26412630579297236}
- {id: 5, label: LOWBODY, length: 0.08975870820752103, volume: 0.23512356758249345,
  height: 0.6461226851851853}
- {id: 6, label: ARM_A, length: 0.17795023339946753, volume: 0.10023470937456855,
  height: 0.7585358796296295}
- {id: 7, label: LEG_A, length: 0.24470075188883775, volume: 0.2454783929311059, height: 0.2470538720538721}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
