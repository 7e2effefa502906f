id: syn-3527
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+legs_together+a_pose+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: legs_together
  left_arm_pose: a_pose
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.24478153185438906, volume: 0.10179059180576631,
  height: 0.8179001721170395}
- {id: 1, label: BODY_LEGS, length: 0.41217338541801324, volume: 0.655660091047041,
  height: 0.3573706591070163}
- {id: 2, label: HEAD, length: 0.12379058847763617, volume: 0.13110773899848255, height: 0.8909321496512366}
- {id: 3, label: ARM_A, length: 0.21925449424996155, volume: 0.11144157814871017,
  height: 0.7523888658080596}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
