id: syn-0076
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.287497223487246, volume: 0.22459143968871595, height: 0.281474233529028}
- {id: 1, label: HEAD_UPARM, length: 0.09028965220225094, volume: 0.15657587548638133,
  height: 0.904109589041096}
- {id: 2, label: BODY_ARM, length: 0.13046089740763037, volume: 0.29105058365758757,
  height: 0.6849315068493149}
- {id: 3, label: LEG_A, length: 0.2786795930248619, volume: 0.2438910505836576, height: 0.2742770167427701}
- {id: 4, label: ARM_A, length: 0.2130726338780107, volume: 0.08389105058365759, height: 0.8298048982980489}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
