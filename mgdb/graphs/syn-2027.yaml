id: syn-2027
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+legs_together+arm_on_body_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: arm_on_body_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.3189459589749819, volume: 0.09740507536729633, height: 0.8227654698242932}
- {id: 1, label: BODY_LEGS, length: 0.5436367471907988, volume: 0.7345926349933218,
  height: 0.3839285714285714}
- {id: 2, label: HEAD_UPARM, length: 0.13741729383421938, volume: 0.1680022896393818,
  height: 0.8961038961038961}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
