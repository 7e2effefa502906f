id: syn-2035
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l+upper_arm_on_body_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.19447849215689345, volume: 0.09685024519049415,
  height: 0.8479755538579068}
- {id: 1, label: BODY, length: 0.035400750116145664, volume: 0.0521501320256507, height: 0.7532467532467532}
- {id: 2, label: HEAD_UPARM, length: 0.08998213876921071, volume: 0.17135043379856657,
  height: 0.8961038961038961}
- {id: 3, label: BODY_LEGS, length: 0.30536308539860646, volume: 0.3147868728781592,
  height: 0.27713795638323935}
- {id: 4, label: LOWBODY, length: 0.04521670286651299, volume: 0.07355714824594492,
  height: 0.6623376623376623}
- {id: 5, label: LEG_A, length: 0.23763720199334393, volume: 0.2148245944926443, height: 0.4457792207792208}
- {id: 6, label: ARM_A, length: 0.09192162869928683, volume: 0.07648057336854017,
  height: 0.7089381207028265}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
