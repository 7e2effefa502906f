id: syn-2087
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.15573912648307653, volume: 0.09537092882991557,
  height: 0.8662626262626264}
- {id: 1, label: LEG_B, length: 0.2118077420238271, volume: 0.24479794933655008, height: 0.2755555555555556}
- {id: 2, label: BODY, length: 0.08963833764895025, volume: 0.03822376357056695, height: 0.7757575757575755}
- {id: 3, label: LOWBODY, length: 0.05846043233903488, volume: 0.15191495778045838,
  height: 0.6808888888888888}
- {id: 4, label: HEAD, length: 0.11680749299820745, volume: 0.1427171290711701, height: 0.9333333333333332}
- {id: 5, label: LEG_A, length: 0.2118077420238271, volume: 0.23356453558504223, height: 0.2755555555555556}
- {id: 6, label: ARM_A, length: 0.15573912648307658, volume: 0.09341073582629676,
  height: 0.8662626262626264}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
