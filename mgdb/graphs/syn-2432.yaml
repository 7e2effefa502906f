id: syn-2432
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_A, length: 0.2318871391338599, volume: 0.2027955271565495, height: 0.48262548262548266}
- {id: 1, label: BODY_LEGS, length: 0.3189185463780677, volume: 0.3487220447284345,
  height: 0.3160083160083159}
- {id: 2, label: ARM_B, length: 0.07627110444972529, volume: 0.14664536741214057,
  height: 0.7094594594594595}
- {id: 3, label: HEAD_UPARM, length: 0.10953413798169645, volume: 0.19472843450479232,
  height: 0.891891891891892}
- {id: 4, label: ARM_A, length: 0.19120323370413236, volume: 0.10303514376996803,
  height: 0.8620689655172418}
- {id: 5, label: UNLABELED, length: 0.03084557033503893, volume: 0.0015175718849840254,
  height: 0.8648648648648649}
- {id: 6, label: UNLABELED, length: 0.041340268017479406, volume: 0.00255591054313099,
  height: 0.8571428571428571}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
