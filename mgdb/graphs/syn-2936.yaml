id: syn-2936
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.2029035055243826, volume: 0.09919413919413918, height: 0.8100042034468264}
- {id: 1, label: LEG_B, length: 0.22201107045073598, volume: 0.2756776556776556, height: 0.26502732240437155}
- {id: 2, label: BODY, length: 0.055275974875025606, volume: 0.14366300366300366,
  height: 0.5997267759562841}
- {id: 3, label: HEAD, length: 0.08626701244375455, volume: 0.1246153846153846, height: 0.859744990892532}
- {id: 4, label: LEG_A, length: 0.2273450029306497, volume: 0.26212454212454206, height: 0.2588638963019443}
- {id: 5, label: ARM_A, length: 0.2061974337754515, volume: 0.09472527472527471, height: 0.8121059268600255}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
