id: syn-0495
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 2
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.37135891977574825, volume: 0.23714834481979435,
  height: 0.31661129568106317}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2592770723409452, volume: 0.5283018867924528,
  height: 0.8071428571428572}
- {id: 2, label: LEG_A, length: 0.3693640078833065, volume: 0.2345497683877528, height: 0.30126984126984113}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
