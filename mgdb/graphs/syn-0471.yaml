id: syn-0471
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2651291319505149, volume: 0.2175002724201809, height: 0.2576995600251414}
- {id: 1, label: BODY_ARM, length: 0.09467624141740291, volume: 0.1945080091533181,
  height: 0.6351351351351351}
- {id: 2, label: HEAD_UPARM, length: 0.13798899687212088, volume: 0.22294867603792093,
  height: 0.8648648648648649}
- {id: 3, label: LEG_A, length: 0.2990101206647085, volume: 0.2550942573825869, height: 0.25991949396204705}
- {id: 4, label: ARM_A, length: 0.2031955090952527, volume: 0.10994878500599324, height: 0.7781919850885369}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
