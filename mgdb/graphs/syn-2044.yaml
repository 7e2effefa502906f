id: syn-2044
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l+hand_on_belly_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.21288258358371795, volume: 0.10042502718197094,
  height: 0.8479755538579068}
- {id: 1, label: LEG_B, length: 0.31650545316903905, volume: 0.2619353563309281, height: 0.2643239113827349}
- {id: 2, label: ARM_A, length: 0.10224951013447492, volume: 0.21112978155579715,
  height: 0.6883116883116883}
- {id: 3, label: HEAD_UPARM, length: 0.09849742233770821, volume: 0.18513393298408617,
  height: 0.8961038961038961}
- {id: 4, label: LEG_A, length: 0.26986503077505997, volume: 0.24137590194721756,
  height: 0.45306965761511214}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
