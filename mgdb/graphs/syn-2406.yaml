id: syn-2406
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+knee_raised_r+knee_raised_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: knee_raised_r
  left_arm_pose: knee_raised_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2528547046517363, volume: 0.2462417788913248, height: 0.46794871794871784}
- {id: 1, label: BODY_ARM, length: 0.08889804701018071, volume: 0.19041653617287818,
  height: 0.6730769230769231}
- {id: 2, label: HEAD_UPARM, length: 0.1126468590987863, volume: 0.1946445349201378,
  height: 0.8846153846153845}
- {id: 3, label: LEG_A, length: 0.28969898194931565, volume: 0.2590823676792985, height: 0.2764423076923077}
- {id: 4, label: ARM_A, length: 0.19417655469319509, volume: 0.10569996868149077,
  height: 0.7637362637362638}
- {id: 5, label: UNLABELED, length: 0.023748812088605593, volume: 0.0015659254619480114,
  height: 0.6217948717948718}
- {id: 6, label: UNLABELED, length: 0.037976040508180355, volume: 0.002348888192922017,
  height: 0.6089743589743588}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
