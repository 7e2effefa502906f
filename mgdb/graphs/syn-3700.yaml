id: syn-3700
topology: ARM+BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+t_pose+hand_on_belly_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: t_pose
  left_arm_pose: hand_on_belly_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.2292839114997723, volume: 0.11363775666564511, height: 0.9033055298115539}
- {id: 1, label: LEG_B, length: 0.2906595211307454, volume: 0.2541832669322709, height: 0.2676365840721376}
- {id: 2, label: BODY_ARM, length: 0.08292299614179893, volume: 0.18522831749923382,
  height: 0.6742263170328372}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.11265417792272205, volume: 0.2087036469506589,
  height: 0.8855421686746988}
- {id: 4, label: LEG_A, length: 0.28447939330496147, volume: 0.23824701195219122,
  height: 0.2621254247760272}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
