id: syn-1220
topology: ARM+BODY_LEGS+HEAD_UPARMS_BODY/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+legs_together+arm_on_body_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: arm_on_body_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.31388432499589974, volume: 0.10817870653936229,
  height: 0.8095034246575342}
- {id: 1, label: BODY_LEGS, length: 0.5063491260469952, volume: 0.6763646189875698,
  height: 0.3701033405431386}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.17976654895710503, volume: 0.21545667447306793,
  height: 0.8767123287671234}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
