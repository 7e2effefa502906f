id: syn-1237
topology: ARM+ARM_C+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.30982651916222165, volume: 0.25361141206211624,
  height: 0.4542619542619543}
- {id: 1, label: ARM_C, length: 0.07302461317544881, volume: 0.10518237630913688,
  height: 0.6486486486486487}
- {id: 2, label: HEAD_UPARM, length: 0.1700725641117201, volume: 0.3080534488985193,
  height: 0.8581081081081082}
- {id: 3, label: LEG_A, length: 0.3506371374173845, volume: 0.25947995666305523, height: 0.27849588719153934}
- {id: 4, label: ARM_A, length: 0.0964391661332249, volume: 0.07367280606717226, height: 0.7173423423423423}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
