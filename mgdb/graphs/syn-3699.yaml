id: syn-3699
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+kick_r+hand_on_belly_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: kick_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.20942690638907568, volume: 0.11521462735363565,
  height: 0.6766459778507973}
- {id: 1, label: LEG_B, length: 0.2803082203940767, volume: 0.2506508445843676, height: 0.3976837582889698}
- {id: 2, label: BODY_ARM, length: 0.10817711549794536, volume: 0.21819943088938668,
  height: 0.6684515841142348}
- {id: 3, label: HEAD_UPARM, length: 0.11205040563392335, volume: 0.19216564751468185,
  height: 0.891143521454238}
- {id: 4, label: LEG_A, length: 0.29003735208497883, volume: 0.22376944965792817,
  height: 0.26056224899598396}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
