id: syn-0332
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l+reach_side_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
  left_arm_pose: reach_side_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18024663137706323, volume: 0.10069996818326439,
  height: 0.7147025602409638}
- {id: 1, label: HEAD, length: 0.07963482195394464, volume: 0.10881323576201081, height: 0.7644148020654045}
- {id: 2, label: BODY, length: 0.1005269210024966, volume: 0.22908049634107538, height: 0.5671509567682496}
- {id: 3, label: LEG_B, length: 0.23514807135000873, volume: 0.2196945593382119, height: 0.22920952101087275}
- {id: 4, label: ARM_A, length: 0.1580697868659351, volume: 0.08860960865415207, height: 0.8430388219544847}
- {id: 5, label: LEG_A, length: 0.2463737674505518, volume: 0.2531021317212854, height: 0.2252488213724462}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
