id: syn-0072
topology: ARM_C+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: hand_on_belly_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
nodes:
- {id: 0, label: ARM_C, length: 0.20615908701185917, volume: 0.10927415789938995,
  height: 0.7383089277279169}
- {id: 1, label: LEG_B, length: 0.29742296947503766, volume: 0.25258597825125984,
  height: 0.2567004169148302}
- {id: 2, label: BODY_ARM, length: 0.10211787185973466, volume: 0.239147732295995,
  height: 0.678082191780822}
- {id: 3, label: HEAD_UPARM, length: 0.10071361185588504, volume: 0.1730174166740341,
  height: 0.903303787268332}
- {id: 4, label: LEG_A, length: 0.29358645979748343, volume: 0.225974714879321, height: 0.2567004169148302}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
