id: syn-0927
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 0
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.3489997678319207, volume: 0.22884784520668427, height: 0.2742424242424242}
- {id: 1, label: LEG_A, length: 0.3476498027632877, volume: 0.21169744942832014, height: 0.29788617886178864}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.3033504294047915, volume: 0.5594547053649956,
  height: 0.7799999999999999}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
