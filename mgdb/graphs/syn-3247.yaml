id: syn-3247
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+t_pose+arm_on_body_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.03174849786191716, volume: 0.0012183978068839476,
  height: 0.9618473895582331}
- {id: 1, label: ARM_A, length: 0.19722125771352117, volume: 0.09404508071885471,
  height: 0.8897407813070465}
- {id: 2, label: UNLABELED, length: 0.022994357115088175, volume: 0.0007614986293024673,
  height: 0.9734939759036144}
- {id: 3, label: LEG_B, length: 0.2751173694343623, volume: 0.25114224794395373, height: 0.2673334848829279}
- {id: 4, label: BODY_ARM, length: 0.10277907908050474, volume: 0.2448979591836735,
  height: 0.680722891566265}
- {id: 5, label: HEAD_UPARM, length: 0.09502206936024414, volume: 0.16448370392933295,
  height: 0.9029803424223208}
- {id: 6, label: LEG_A, length: 0.2751173694343623, volume: 0.2434511117879988, height: 0.26710616049102065}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
