id: syn-1243
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+kick_r+hand_on_belly_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: kick_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: UNLABELED, length: 0.023913144436812236, volume: 0.0035486160397445,
  height: 0.5270270270270271}
- {id: 1, label: ARM_A, length: 0.17624901086372896, volume: 0.11133782824698367,
  height: 0.7032432432432432}
- {id: 2, label: UNLABELED, length: 0.024705503246588864, volume: 0.0006210078069552873,
  height: 0.5337837837837838}
- {id: 3, label: LEG_B, length: 0.26833925933206504, volume: 0.24112845990063872,
  height: 0.41453615777940106}
- {id: 4, label: BODY_ARM, length: 0.10410616379573351, volume: 0.21637686302342082,
  height: 0.6756756756756757}
- {id: 5, label: HEAD_UPARM, length: 0.11308184981975936, volume: 0.18931866572036907,
  height: 0.891891891891892}
- {id: 6, label: LEG_A, length: 0.28960506850531215, volume: 0.23766855926188785,
  height: 0.27177177177177164}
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
