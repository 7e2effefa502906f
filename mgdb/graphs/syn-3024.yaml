id: syn-3024
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 2
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24096245362142948, volume: 0.12373941847626058,
  height: 0.18866729977841093}
- {id: 1, label: ARM_A, length: 0.2345387587599377, volume: 0.11196172248803828, height: 0.6530635573845451}
- {id: 2, label: LEG_A, length: 0.22438775397958358, volume: 0.1139492086860508, height: 0.19119119119119113}
- {id: 3, label: BODY_LEGS, length: 0.18293503857737517, volume: 0.5051159366948841,
  height: 0.5927253418292845}
- {id: 4, label: HEAD_UPARM, length: 0.11717599506167417, volume: 0.14523371365476628,
  height: 0.8946044810242342}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
