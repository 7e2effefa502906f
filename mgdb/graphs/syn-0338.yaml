id: syn-0338
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_r+arm_on_body_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_B, length: 0.2756869693742318, volume: 0.23544067268763624, height: 0.41269841269841273}
- {id: 1, label: ARM_A, length: 0.2221214345632103, volume: 0.10510744316412332, height: 0.8339538346984361}
- {id: 2, label: BODY_ARM, length: 0.10170828667698927, volume: 0.24307069448769852,
  height: 0.6387130801687764}
- {id: 3, label: LEG_A, length: 0.3042457216482992, volume: 0.2584864528184366, height: 0.2485782425243073}
- {id: 4, label: HEAD_UPARM, length: 0.09623758773726934, volume: 0.15789473684210525,
  height: 0.8291139240506329}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
