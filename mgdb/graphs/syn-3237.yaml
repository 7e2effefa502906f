id: syn-3237
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l+reach_side_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
  left_arm_pose: reach_side_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.012904805005030662, volume: 0.0005362751857810465,
  height: 0.7765957446808511}
- {id: 1, label: ARM_B, length: 0.17402021015304564, volume: 0.09331188232590208,
  height: 0.7269982748706154}
- {id: 2, label: UNLABELED, length: 0.014106143936429201, volume: 0.0006894966674327741,
  height: 0.7845744680851063}
- {id: 3, label: HEAD, length: 0.0832547556157994, volume: 0.11591205086953191, height: 0.7656445556946182}
- {id: 4, label: BODY, length: 0.08007182813700703, volume: 0.1937485635486095, height: 0.580082742316785}
- {id: 5, label: ARM_A, length: 0.15741572904017312, volume: 0.10472688270895579,
  height: 0.8352726063829787}
- {id: 6, label: LEG_B, length: 0.23338941444450612, volume: 0.24155366582394852,
  height: 0.23958333333333331}
- {id: 7, label: LEG_A, length: 0.24483711366800892, volume: 0.24952118286983835,
  height: 0.23529411764705882}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
