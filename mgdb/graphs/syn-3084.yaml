id: syn-3084
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.27470767843787636, volume: 0.27100962941348117,
  height: 0.25008944543828254}
- {id: 1, label: HEAD_UPARM, length: 0.11854878653365485, volume: 0.19317187044061865,
  height: 0.8461538461538461}
- {id: 2, label: BODY_ARM, length: 0.0778907481870943, volume: 0.1695360373504523,
  height: 0.5846153846153846}
- {id: 3, label: LEG_A, length: 0.2851098582767702, volume: 0.258170411438576, height: 0.24335664335664325}
- {id: 4, label: ARM_A, length: 0.24374292856460414, volume: 0.10811205135687191,
  height: 0.78698224852071}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
