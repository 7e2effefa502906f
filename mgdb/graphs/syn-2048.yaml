id: syn-2048
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+walk_l+hand_on_belly_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: walk_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.22195234120715196, volume: 0.1086851976531692, height: 0.7980952380952379}
- {id: 1, label: LEG_B, length: 0.25814552082747766, volume: 0.24218524574396463,
  height: 0.2934472934472933}
- {id: 2, label: BODY_ARM, length: 0.10346843874743504, volume: 0.23458690006732713,
  height: 0.6728395061728395}
- {id: 3, label: HEAD_UPARM, length: 0.09836369470428363, volume: 0.1785130326055593,
  height: 0.8933333333333332}
- {id: 4, label: LEG_A, length: 0.31807000451365175, volume: 0.23602962392997984,
  height: 0.25711583924349873}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
