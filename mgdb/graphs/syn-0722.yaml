id: syn-0722
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_r+knee_raised_r+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_r
  left_arm_pose: knee_raised_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2692213713027299, volume: 0.2372146118721461, height: 0.4506498068141905}
- {id: 1, label: BODY_ARM, length: 0.10266457253397089, volume: 0.20342465753424657,
  height: 0.6917808219178082}
- {id: 2, label: HEAD_UPARM, length: 0.10090410171432675, volume: 0.18401826484018263,
  height: 0.8972602739726028}
- {id: 3, label: LEG_A, length: 0.32391760546610093, volume: 0.28219178082191776,
  height: 0.2762091137824993}
- {id: 4, label: ARM_A, length: 0.2032923489828715, volume: 0.09315068493150684, height: 0.8257705479452054}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
