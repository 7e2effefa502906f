id: syn-1938
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+legs_together+arm_raised_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: legs_together
  left_arm_pose: arm_raised_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23961105200860827, volume: 0.09979190314037079,
  height: 0.6739674593241551}
- {id: 1, label: BODY_LEGS, length: 0.38778609277745607, volume: 0.6812334468407113,
  height: 0.30935494765282}
- {id: 2, label: HEAD, length: 0.09756816359692101, volume: 0.11946651532349603, height: 0.7386968085106383}
- {id: 3, label: ARM_A, length: 0.27503469161701466, volume: 0.09950813469542187,
  height: 0.8241725768321513}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
