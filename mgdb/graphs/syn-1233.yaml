id: syn-1233
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together+upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.28192416975107565, volume: 0.10973121618025372,
  height: 0.8086342880863427}
- {id: 1, label: BODY_LEGS, length: 0.4277166010520487, volume: 0.6193559833229842,
  height: 0.3566625155666251}
- {id: 2, label: HEAD_UPARM, length: 0.16170430494770202, volume: 0.18273751441497385,
  height: 0.8759913482335976}
- {id: 3, label: ARM_A, length: 0.12865492424917369, volume: 0.08817528608178835,
  height: 0.7123287671232877}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
