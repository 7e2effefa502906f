id: syn-0355
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.312776786171283, volume: 0.2452543659832954, height: 0.44694498804087845}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.13278758555286954, volume: 0.23264996203492788,
  height: 0.8767123287671234}
- {id: 2, label: BODY_ARM, length: 0.09280102557089757, volume: 0.17934700075930146,
  height: 0.67053038285915}
- {id: 3, label: LEG_A, length: 0.3464167171959755, volume: 0.25208807896735, height: 0.26900933095096274}
- {id: 4, label: ARM_A, length: 0.11521788550897434, volume: 0.0906605922551253, height: 0.7174657534246576}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
