id: syn-3117
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_r+t_pose+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_r
  left_arm_pose: t_pose
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02465263128546914, volume: 0.0009218713989398478,
  height: 0.9934065934065934}
- {id: 1, label: ARM_B, length: 0.1775254787464, volume: 0.10386417761388952, height: 0.8318978318978318}
- {id: 2, label: LEG_B, length: 0.21656496941054615, volume: 0.24145348390566182,
  height: 0.42721770982640545}
- {id: 3, label: BODY, length: 0.07849824767930855, volume: 0.17131443496965504, height: 0.6265890971773326}
- {id: 4, label: HEAD, length: 0.07726355716720937, volume: 0.11884458784666205, height: 0.8235294117647058}
- {id: 5, label: ARM_A, length: 0.17752547874640007, volume: 0.10655296919413075,
  height: 0.7769527769527769}
- {id: 6, label: LEG_A, length: 0.2479696369646667, volume: 0.2570484750710609, height: 0.24431543299467826}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
