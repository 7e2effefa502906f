id: syn-4140
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 420
nodes:
- {id: 0, label: LEG_A, length: 0.23931420491442823, volume: 0.2021373647856119, height: 0.2752136752136751}
- {id: 1, label: ARM_A, length: 0.1641275308015442, volume: 0.09943959337938225, height: 0.7540740740740741}
- {id: 2, label: BODY, length: 0.11558144375660208, volume: 0.29792779877492503, height: 0.6339393939393939}
- {id: 3, label: LEG_B, length: 0.2208668497818844, volume: 0.18623745601459663, height: 0.22861788617886172}
- {id: 4, label: HEAD, length: 0.0836232564088362, volume: 0.11051739867066336, height: 0.8991666666666666}
- {id: 5, label: ARM_B, length: 0.17648671433670485, volume: 0.1037403883748208, height: 0.7457471264367816}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
