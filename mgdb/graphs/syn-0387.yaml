id: syn-0387
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2827236520517796, volume: 0.25999121651295565, height: 0.24607571560480143}
- {id: 1, label: HEAD_UPARM, length: 0.09879426309747648, volume: 0.15356463182550142,
  height: 0.868421052631579}
- {id: 2, label: BODY_ARM, length: 0.1039262445501589, volume: 0.22866344605475042,
  height: 0.6052631578947368}
- {id: 3, label: UNLABELED, length: 0.017459461827039092, volume: 0.0076123554384423964,
  height: 0.45614035087719296}
- {id: 4, label: ARM_A, length: 0.2404916973324922, volume: 0.14243888156931636, height: 0.6549707602339182}
- {id: 5, label: LEG_A, length: 0.25660468114105384, volume: 0.20772946859903385,
  height: 0.23196881091617924}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
