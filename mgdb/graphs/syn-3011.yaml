id: syn-3011
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 0
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.33315237530823716, volume: 0.23029941903768808,
  height: 0.2805742951046532}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2861422637252929, volume: 0.5261433040369432,
  height: 0.7863595302619693}
- {id: 2, label: LEG_A, length: 0.3807053609664699, volume: 0.24355727692536866, height: 0.2753442840550855}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
