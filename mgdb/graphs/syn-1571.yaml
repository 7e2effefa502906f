id: syn-1571
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+t_pose+walk_r+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: t_pose
  left_arm_pose: walk_r
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16911573562544832, volume: 0.10534006376195534,
  height: 0.8478945297127116}
- {id: 1, label: LEG_B, length: 0.2524460480522582, volume: 0.23817747077577042, height: 0.2631857937980387}
- {id: 2, label: BODY, length: 0.08506670353400148, volume: 0.21240701381509028, height: 0.6764705882352939}
- {id: 3, label: HEAD, length: 0.07946500799591343, volume: 0.12128055260361316, height: 0.9077922077922076}
- {id: 4, label: LEG_A, length: 0.24878612496068378, volume: 0.22980871413390005,
  height: 0.2631857937980387}
- {id: 5, label: ARM_A, length: 0.16512037983169475, volume: 0.09298618490967055,
  height: 0.7058682058682059}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
