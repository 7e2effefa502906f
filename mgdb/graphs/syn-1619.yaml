id: syn-1619
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+t_pose+reach_side_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: t_pose
  left_arm_pose: reach_side_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.17439410306933714, volume: 0.10193707926913038,
  height: 0.6800963081861959}
- {id: 1, label: HEAD, length: 0.0830046571336067, volume: 0.10908091770847644, height: 0.7853932584269661}
- {id: 2, label: BODY, length: 0.09256459744781363, volume: 0.22420662178870723, height: 0.5852610707204229}
- {id: 3, label: ARM_A, length: 0.16873369896887527, volume: 0.08545129825525485,
  height: 0.8634250290585043}
- {id: 4, label: LEG_B, length: 0.24240867309440697, volume: 0.24330265146311306,
  height: 0.22770006879156154}
- {id: 5, label: LEG_A, length: 0.23889427028596022, volume: 0.23602143151531807,
  height: 0.22770006879156154}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
