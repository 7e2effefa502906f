id: syn-1197
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_r+lunge_l+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_r
  left_arm_pose: lunge_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.24700547494224653, volume: 0.2222829055161114, height: 0.44777209642074517}
- {id: 1, label: BODY_ARM, length: 0.08338707458712782, volume: 0.15747314764245401,
  height: 0.668918918918919}
- {id: 2, label: LEG_A, length: 0.31162179886922026, volume: 0.2970143819406517, height: 0.29054054054054057}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.12566943528259605, volume: 0.21390861095940286,
  height: 0.8783783783783784}
- {id: 4, label: ARM_A, length: 0.23231621631880936, volume: 0.10932095394137993,
  height: 0.8680445151033388}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
