id: syn-1614
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.17615009683479838, volume: 0.09994538503549973,
  height: 0.6898876404494381}
- {id: 1, label: HEAD, length: 0.09026365409661656, volume: 0.113599126160568, height: 0.7808988764044943}
- {id: 2, label: LOWBODY, length: 0.08300596230499764, volume: 0.19675040961223375,
  height: 0.5898876404494382}
- {id: 3, label: BODY, length: 0.012389654873234603, volume: 0.010376843255051884,
  height: 0.6853932584269663}
- {id: 4, label: LEG_B, length: 0.20800154654921635, volume: 0.2490442381212452, height: 0.4107974787613045}
- {id: 5, label: ARM_A, length: 0.17433248075661592, volume: 0.07687056253413435,
  height: 0.8576779026217227}
- {id: 6, label: LEG_A, length: 0.2558566045845206, volume: 0.25341343528126703, height: 0.2280237937871778}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
