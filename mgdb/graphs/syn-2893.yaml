id: syn-2893
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+t_pose+hand_on_belly_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: t_pose
  left_arm_pose: hand_on_belly_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_A, length: 0.22975905459077275, volume: 0.10357635572535287,
  height: 0.8393365893365894}
- {id: 1, label: LEG_B, length: 0.2914533467070089, volume: 0.25798577947575085, height: 0.27050264550264547}
- {id: 2, label: BODY_ARM, length: 0.08473114972482253, volume: 0.20545473840602782,
  height: 0.6790382819794585}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.10260310227038692, volume: 0.18603417170752415,
  height: 0.8926482873851296}
- {id: 4, label: LEG_A, length: 0.29145334670700895, volume: 0.2469489546853444, height: 0.27050264550264547}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
