id: syn-3968
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3930
nodes:
- {id: 0, label: ARM_B, length: 0.1634213669773267, volume: 0.087527352297593, height: 0.8485280151946819}
- {id: 1, label: HEAD, length: 0.08363398967976486, volume: 0.12499999999999999, height: 0.8325791855203618}
- {id: 2, label: BODY, length: 0.08700678305943206, volume: 0.19857768052516409, height: 0.609775641025641}
- {id: 3, label: ARM_A, length: 0.16634552694696483, volume: 0.0961433260393873, height: 0.8424908424908425}
- {id: 4, label: LEG_B, length: 0.24671320422857512, volume: 0.2546498905908096, height: 0.263267740011926}
- {id: 5, label: LEG_A, length: 0.2528791291079363, volume: 0.23810175054704594, height: 0.2532051282051282}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
