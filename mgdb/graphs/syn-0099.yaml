id: syn-0099
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 1
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.3697547145600421, volume: 0.23292019347037485, height: 0.2680572851805728}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2672606272248757, volume: 0.536577992744861,
  height: 0.7808219178082191}
- {id: 2, label: LEG_A, length: 0.36298465821508225, volume: 0.23050181378476423,
  height: 0.2680572851805728}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
