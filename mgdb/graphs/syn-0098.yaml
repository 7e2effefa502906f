id: syn-0098
topology: ARM+HEAD_BODY_ARMS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 0
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.32334132149275574, volume: 0.21087513179695735,
  height: 0.2743973664649038}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.13056459497868028, volume: 0.23512577195360745,
  height: 0.6843943056674725}
- {id: 2, label: HEAD_UPARM, length: 0.13289249941561881, volume: 0.21283325802078623,
  height: 0.8972602739726028}
- {id: 3, label: LEG_A, length: 0.3318191155297674, volume: 0.23437264648290404, height: 0.30466178188382714}
- {id: 4, label: ARM_A, length: 0.08138246858317792, volume: 0.10679319174574484,
  height: 0.8054794520547943}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
