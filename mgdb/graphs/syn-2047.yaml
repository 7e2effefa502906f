id: syn-2047
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+lunge_l+hand_on_belly_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: lunge_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.19132134008249171, volume: 0.1097066769587032, height: 0.7423510466988729}
- {id: 1, label: BODY_ARM, length: 0.10455006743602, volume: 0.21053647240447704,
  height: 0.6376811594202898}
- {id: 2, label: HEAD_UPARM, length: 0.11263457749697987, volume: 0.19287919722115013,
  height: 0.8768115942028988}
- {id: 3, label: LEG_B, length: 0.3037071175269567, volume: 0.26013122346584333, height: 0.2615436467812605}
- {id: 4, label: LEG_A, length: 0.28778689745755176, volume: 0.22674642994982633,
  height: 0.2732919254658385}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
