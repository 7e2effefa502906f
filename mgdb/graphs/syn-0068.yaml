id: syn-0068
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: BODY_ARM, length: 0.10270762267135448, volume: 0.24991175432403812,
  height: 0.678082191780822}
- {id: 1, label: LEG_B, length: 0.29914064567067167, volume: 0.23614542887398518,
  height: 0.2567004169148302}
- {id: 2, label: HEAD_UPARM, length: 0.10129525278955775, volume: 0.17057889163430992,
  height: 0.903303787268332}
- {id: 3, label: LEG_A, length: 0.2952819793945229, volume: 0.24046946699611718, height: 0.2567004169148302}
- {id: 4, label: ARM_A, length: 0.20157449947389305, volume: 0.10289445817154959,
  height: 0.8484848484848484}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
