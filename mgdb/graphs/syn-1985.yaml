id: syn-1985
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.16416567131880214, volume: 0.0988800612616062, height: 0.6847643097643096}
- {id: 1, label: BODY, length: 0.07782639701684008, volume: 0.18684789891834977, height: 0.6452922077922076}
- {id: 2, label: HEAD, length: 0.08314068791599896, volume: 0.12137455728917393, height: 0.885653409090909}
- {id: 3, label: LEG_B, length: 0.24723647782259944, volume: 0.25251268306690916,
  height: 0.27343199436222687}
- {id: 4, label: ARM_A, length: 0.1963380385978855, volume: 0.10127309275390065, height: 0.8313882063882061}
- {id: 5, label: LEG_A, length: 0.2312927273278738, volume: 0.2391117067100603, height: 0.2864357864357864}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
