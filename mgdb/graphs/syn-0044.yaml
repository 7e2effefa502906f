id: syn-0044
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.3813687597985323, volume: 0.25667722951561794, height: 0.2728579643473259}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.231860367366123, volume: 0.49886826618379354,
  height: 0.7905405405405405}
- {id: 2, label: LEG_A, length: 0.3867708728353448, volume: 0.24445450430058852, height: 0.27257044278320863}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
