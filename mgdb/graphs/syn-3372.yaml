id: syn-3372
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 0
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.19983196575898948, volume: 0.12847938950397197,
  height: 0.7575}
- {id: 1, label: BODY_ARM, length: 0.09874047528588648, volume: 0.20016263213861266,
  height: 0.6870098039215686}
- {id: 2, label: HEAD_UPARM, length: 0.11751196672161636, volume: 0.20322762244323514,
  height: 0.89375}
- {id: 3, label: LEG_B, length: 0.2979580420425494, volume: 0.2373178207293426, height: 0.2815972222222222}
- {id: 4, label: LEG_A, length: 0.2859575501909583, volume: 0.23081253518483769, height: 0.2815972222222222}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
