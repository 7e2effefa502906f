id: syn-1991
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARMS_BODY+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_A, length: 0.26110555542309327, volume: 0.21038007343455392,
  height: 0.46440342781806193}
- {id: 1, label: BODY_LEGS, length: 0.33200975678151634, volume: 0.3431576858191922,
  height: 0.2935435435435435}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.10840468173922001, volume: 0.2080976481095564,
  height: 0.8851351351351352}
- {id: 3, label: BODY_ARM, length: 0.06139931383989188, volume: 0.13069365882703185,
  height: 0.7027027027027027}
- {id: 4, label: ARM_A, length: 0.23708069221627856, volume: 0.10767093380966557,
  height: 0.8534850640113798}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
