id: syn-1566
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r+walk_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
  left_arm_pose: walk_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.25637382077014725, volume: 0.22774732445836596,
  height: 0.46634615384615385}
- {id: 1, label: BODY_ARM, length: 0.10523861685611059, volume: 0.24784651527016444,
  height: 0.6794871794871795}
- {id: 2, label: LEG_A, length: 0.3269793875946077, volume: 0.27421038893239363, height: 0.2657790927021696}
- {id: 3, label: HEAD_UPARM, length: 0.11180333246863682, volume: 0.15544244322631168,
  height: 0.8910256410256411}
- {id: 4, label: ARM_A, length: 0.19960484231049774, volume: 0.09475332811276428,
  height: 0.7005494505494506}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
