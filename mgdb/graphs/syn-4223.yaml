id: syn-4223
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 660
nodes:
- {id: 0, label: ARM_B, length: 0.17091486445714021, volume: 0.08502135868816317,
  height: 0.8016826923076923}
- {id: 1, label: LEG_B, length: 0.24386090470015045, volume: 0.2401818933443572, height: 0.282051282051282}
- {id: 2, label: BODY, length: 0.10111153014753678, volume: 0.2319140140553948, height: 0.6801619433198381}
- {id: 3, label: LEG_A, length: 0.22837044612742516, volume: 0.23839051949841533,
  height: 0.32371794871794873}
- {id: 4, label: HEAD, length: 0.0792838941202671, volume: 0.11175416838914153, height: 0.9094017094017093}
- {id: 5, label: ARM_A, length: 0.1764583604474802, volume: 0.09273804602452805, height: 0.8660477453580901}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
