id: syn-2028
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+t_pose+arm_on_body_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02649238162108148, volume: 0.0013588275259633117,
  height: 0.9558441558441556}
- {id: 1, label: UNLABELED, length: 0.02010292372420062, volume: 0.0007764728719790353,
  height: 0.9675324675324675}
- {id: 2, label: ARM_A, length: 0.19493296850279937, volume: 0.09793264097835581,
  height: 0.8896802122608573}
- {id: 3, label: LEG_B, length: 0.28532185708969854, volume: 0.2581772299330292, height: 0.26785714285714285}
- {id: 4, label: BODY_ARM, length: 0.08429608416619842, volume: 0.21343298068523733,
  height: 0.6693722943722943}
- {id: 5, label: HEAD_UPARM, length: 0.10399920282310215, volume: 0.1890711443268951,
  height: 0.8893698893698895}
- {id: 6, label: LEG_A, length: 0.2848545820729195, volume: 0.23925070367854026, height: 0.26785714285714285}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
