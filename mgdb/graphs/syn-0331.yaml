id: syn-0331
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together+reach_side_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
  left_arm_pose: reach_side_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.2512420047661509, volume: 0.10245223409056715, height: 0.5950520833333333}
- {id: 1, label: HEAD, length: 0.09911949580795243, volume: 0.1038062283737024, height: 0.7674319727891157}
- {id: 2, label: BODY_LEGS, length: 0.4350835329197184, volume: 0.7120505491199037,
  height: 0.31749231950844853}
- {id: 3, label: ARM_A, length: 0.21455496650617828, volume: 0.08169098841582668,
  height: 0.8450176366843035}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
