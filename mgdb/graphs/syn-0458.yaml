id: syn-0458
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.21764893340276809, volume: 0.2331274564851207, height: 0.361861861861862}
- {id: 1, label: LOWBODY, length: 0.06655268241529641, volume: 0.173385738349242,
  height: 0.625}
- {id: 2, label: LEG_A, length: 0.2223312460194459, volume: 0.24581695676586188, height: 0.27083333333333326}
- {id: 3, label: BODY, length: 0.0206849869586922, volume: 0.02638966872543515, height: 0.736111111111111}
- {id: 4, label: ARM_B, length: 0.1911046098070189, volume: 0.0883773161145424, height: 0.9040404040404041}
- {id: 5, label: ARM_A, length: 0.19558776664930794, volume: 0.11914654688377316,
  height: 0.6190476190476192}
- {id: 6, label: HEAD, length: 0.0860897747474706, volume: 0.11375631667602472, height: 0.8680555555555556}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
