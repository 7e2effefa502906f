id: syn-2492
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+kick_r+hand_on_belly_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: kick_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.20329360858201379, volume: 0.10219755151699489,
  height: 0.6839080459770115}
- {id: 1, label: BODY_ARM, length: 0.1088851364418152, volume: 0.23496312067523378,
  height: 0.678984414278532}
- {id: 2, label: HEAD_UPARM, length: 0.10853076703337325, volume: 0.181811269105011,
  height: 0.8910256410256411}
- {id: 3, label: LEG_B, length: 0.2963306479103465, volume: 0.24614097787240513, height: 0.40364265364265367}
- {id: 4, label: LEG_A, length: 0.28295984003245117, volume: 0.2348870808303551, height: 0.2701400254591743}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
