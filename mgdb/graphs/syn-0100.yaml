id: syn-0100
topology: ARM+BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 2
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.3427895525502963, volume: 0.2269569245020843, height: 0.29468599033816434}
- {id: 1, label: ARM_A, length: 0.0937950484806282, volume: 0.11826462868612012, height: 0.8063241106719367}
- {id: 2, label: BODY_ARM, length: 0.11767352406886099, volume: 0.21676702176933768,
  height: 0.7101449275362319}
- {id: 3, label: LEG_A, length: 0.3370906161364414, volume: 0.23575729504400186, height: 0.3040257648953301}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.10865125876377311, volume: 0.20225412999845607,
  height: 0.9072463768115939}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
