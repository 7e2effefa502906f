id: syn-2284
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.24101675076418907, volume: 0.11378380348421897,
  height: 0.6628415300546449}
- {id: 1, label: LEG_B, length: 0.27981979029441917, volume: 0.2810700488373788, height: 0.27753810756399194}
- {id: 2, label: LOWARM_A, length: 0.07543709908983698, volume: 0.1476055106057293,
  height: 0.6057166876839007}
- {id: 3, label: HEAD_UPARM, length: 0.12864567792557896, volume: 0.18791457103287412,
  height: 0.8524590163934427}
- {id: 4, label: LEG_A, length: 0.27508068192597573, volume: 0.26962606603979883,
  height: 0.26836672738312084}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
