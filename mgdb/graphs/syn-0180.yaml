id: syn-0180
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: walk_l
nodes:
- {id: 0, label: BODY_ARM, length: 0.11527288591570893, volume: 0.27318796068796064,
  height: 0.6597222222222222}
- {id: 1, label: LEG_B, length: 0.28551831783418463, volume: 0.21452702702702703,
  height: 0.26422764227642276}
- {id: 2, label: HEAD_UPARM, length: 0.09570392947844447, volume: 0.1673832923832924,
  height: 0.888888888888889}
- {id: 3, label: LEG_A, length: 0.29914863106084116, volume: 0.24355036855036852,
  height: 0.25966183574879215}
- {id: 4, label: ARM_A, length: 0.20435623571082084, volume: 0.10135135135135134,
  height: 0.8308080808080808}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
