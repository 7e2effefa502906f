id: syn-0848
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.20615908701185917, volume: 0.10422734092313123,
  height: 0.7397260273972603}
- {id: 1, label: LEG_B, length: 0.29742296947503766, volume: 0.2521401465007502, height: 0.2567004169148302}
- {id: 2, label: BODY_ARM, length: 0.10211787185973466, volume: 0.24808048715912098,
  height: 0.678082191780822}
- {id: 3, label: HEAD_UPARM, length: 0.10071361185588504, volume: 0.1699761715647339,
  height: 0.903303787268332}
- {id: 4, label: LEG_A, length: 0.29358645979748343, volume: 0.2255758538522637, height: 0.2567004169148302}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
