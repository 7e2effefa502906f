id: syn-1542
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_r+arms_raised+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_r
  left_arm_pose: arms_raised
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.254469584426357, volume: 0.24913263944488925, height: 0.4107974787613045}
- {id: 1, label: HEAD_UPARM, length: 0.10751344153699176, volume: 0.1638644248732319,
  height: 0.7862965410883455}
- {id: 2, label: BODY_ARM, length: 0.10915997115172082, volume: 0.23418734987990392,
  height: 0.5959462436660057}
- {id: 3, label: LEG_A, length: 0.31238155512065563, volume: 0.2572724846543902, height: 0.2280237937871778}
- {id: 4, label: ARM_A, length: 0.21647544776427483, volume: 0.09554310114758474,
  height: 0.8335145584148846}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
