id: syn-1115
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_r+arms_forward+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_r
  left_arm_pose: arms_forward
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.26391496102769846, volume: 0.21989624101210523,
  height: 0.44777209642074517}
- {id: 1, label: BODY_ARM, length: 0.08909558197048546, volume: 0.1573677983070902,
  height: 0.668918918918919}
- {id: 2, label: LEG_A, length: 0.3329547854078167, volume: 0.29707836534085735, height: 0.29054054054054057}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.12947624553814455, volume: 0.2205333576044416,
  height: 0.8783783783783784}
- {id: 4, label: ARM_A, length: 0.18455842605585476, volume: 0.1051242377355056, height: 0.8336798336798338}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
