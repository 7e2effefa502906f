id: syn-1236
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l+upper_arm_on_body_l+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.19620140387472232, volume: 0.09502539849360658,
  height: 0.7783783783783785}
- {id: 1, label: BODY, length: 0.04980120513503526, volume: 0.07969872131721842, height: 0.7432432432432432}
- {id: 2, label: HEAD_UPARM, length: 0.09608443988242887, volume: 0.163601331231389,
  height: 0.8986486486486487}
- {id: 3, label: LOWBODY, length: 0.038990017110998886, volume: 0.052898931511648276,
  height: 0.6486486486486487}
- {id: 4, label: LEG_A, length: 0.22198682211154266, volume: 0.20091084252933963,
  height: 0.44633204633204643}
- {id: 5, label: BODY_LEGS, length: 0.3076478689099295, volume: 0.3204589245051673,
  height: 0.29757308328736903}
- {id: 6, label: ARM_A, length: 0.08928824297534244, volume: 0.08740585041163075,
  height: 0.7036036036036035}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
