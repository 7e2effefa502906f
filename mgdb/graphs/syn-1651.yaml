id: syn-1651
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l+hand_on_belly_l+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: LEG_B, length: 0.3139346723571155, volume: 0.26537216828478966, height: 0.26018099547511314}
- {id: 1, label: ARM_A, length: 0.2211240619275781, volume: 0.10369471413160734, height: 0.7688422688422687}
- {id: 2, label: LEG_A, length: 0.25915135191704974, volume: 0.2359762675296656, height: 0.4687304565353346}
- {id: 3, label: BODY_ARM, length: 0.09883544852128325, volume: 0.2196601941747573,
  height: 0.6794871794871795}
- {id: 4, label: HEAD_UPARM, length: 0.10695446527697341, volume: 0.17529665587918017,
  height: 0.8910256410256411}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
