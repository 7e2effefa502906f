id: syn-0457
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19361621464768075, volume: 0.08216899534264803,
  height: 0.8982761563406723}
- {id: 1, label: LEG_B, length: 0.22758845049913579, volume: 0.2714570858283433, height: 0.294238683127572}
- {id: 2, label: BODY, length: 0.017464690415813167, volume: 0.016966067864271458,
  height: 0.7301587301587301}
- {id: 3, label: HEAD, length: 0.0801809218095836, volume: 0.11155466844089598, height: 0.86432350718065}
- {id: 4, label: LOWBODY, length: 0.07614782580741412, volume: 0.17210024395653137,
  height: 0.6031746031746031}
- {id: 5, label: LEG_A, length: 0.21586079776769262, volume: 0.2522732313151475, height: 0.25720164609053503}
- {id: 6, label: ARM_A, length: 0.18914109905268003, volume: 0.09347970725216234,
  height: 0.8503157535415599}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
