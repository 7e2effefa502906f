id: syn-3702
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+walk_r+hand_on_belly_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: walk_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.0368493188059881, volume: 0.0026006191950464393,
  height: 0.9071134626690184}
- {id: 1, label: ARM_A, length: 0.19717413617668747, volume: 0.10786377708978327,
  height: 0.8564814814814815}
- {id: 2, label: UNLABELED, length: 0.024603940320210266, volume: 0.0010526315789473684,
  height: 0.9053497942386831}
- {id: 3, label: LEG_B, length: 0.2840277223002175, volume: 0.24835913312693494, height: 0.2503832808843701}
- {id: 4, label: BODY_ARM, length: 0.08835548583105333, volume: 0.19702786377708975,
  height: 0.6543209876543209}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.11432016958009261, volume: 0.20421052631578945,
  height: 0.8825102880658436}
- {id: 6, label: LEG_A, length: 0.2546692269857507, volume: 0.23888544891640864, height: 0.2725194330132602}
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
