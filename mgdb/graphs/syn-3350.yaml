id: syn-3350
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1920741530758242, volume: 0.1164514586322334, height: 0.7996323529411765}
- {id: 1, label: LEG_B, length: 0.22682105697849464, volume: 0.24611429937828797,
  height: 0.38977272727272727}
- {id: 2, label: BODY, length: 0.0706725716983496, volume: 0.1550095648015304, height: 0.6633333333333333}
- {id: 3, label: HEAD, length: 0.08502527710845038, volume: 0.12948350071736014, height: 0.886842105263158}
- {id: 4, label: LEG_A, length: 0.24859389880043586, volume: 0.23780487804878053,
  height: 0.27099999999999996}
- {id: 5, label: ARM_A, length: 0.17681304233844525, volume: 0.11513629842180777,
  height: 0.7404411764705883}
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
