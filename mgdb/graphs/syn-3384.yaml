id: syn-3384
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 2
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.26952124095103847, volume: 0.5315957247327958,
  height: 0.7948717948717948}
- {id: 1, label: LEG_B, length: 0.3803509123161807, volume: 0.22757672354522157, height: 0.29139957264957267}
- {id: 2, label: LEG_A, length: 0.3501278467327808, volume: 0.2408275517219826, height: 0.2948717948717949}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
