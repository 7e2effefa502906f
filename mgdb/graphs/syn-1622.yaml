id: syn-1622
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: BODY_ARM, length: 0.11663936157980268, volume: 0.27321668909825036,
  height: 0.6011235955056181}
- {id: 1, label: HEAD_UPARM, length: 0.10546088890679411, volume: 0.14347240915208612,
  height: 0.7808988764044943}
- {id: 2, label: LEG_B, length: 0.254228903115035, volume: 0.2430686406460296, height: 0.4102493833927103}
- {id: 3, label: ARM_A, length: 0.21221560672593498, volume: 0.07940780619111709,
  height: 0.8576779026217227}
- {id: 4, label: LEG_A, length: 0.31145523967243327, volume: 0.2608344549125168, height: 0.2280237937871778}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
