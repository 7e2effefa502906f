id: syn-3683
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l+arm_on_body_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.05928655025904672, volume: 0.039968414019316036,
  height: 0.7253333333333333}
- {id: 1, label: ARM_A, length: 0.20063179174690376, volume: 0.13873534592723075,
  height: 0.6899047619047619}
- {id: 2, label: BODY, length: 0.018094712615088594, volume: 0.011844742756484235,
  height: 0.7566666666666665}
- {id: 3, label: LEG_B, length: 0.2624419173595141, volume: 0.21022899835995865, height: 0.2506060606060606}
- {id: 4, label: UNLABELED, length: 0.013791633706034482, volume: 0.005223835266962278,
  height: 0.5125925925925925}
- {id: 5, label: BODY_ARM, length: 0.08246756834981346, volume: 0.167223470813339,
  height: 0.6394771241830065}
- {id: 6, label: HEAD_UPARM, length: 0.10599700804220104, volume: 0.18617505922371375,
  height: 0.8733333333333332}
- {id: 7, label: LEG_A, length: 0.25728881792139785, volume: 0.24060013363299518,
  height: 0.2715839243498819}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
