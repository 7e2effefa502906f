id: syn-2773
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1897326112275964, volume: 0.10149413020277481, height: 0.7269362939466033}
- {id: 1, label: LEG_B, length: 0.23958130696403326, volume: 0.25987193169690503,
  height: 0.2342497136311569}
- {id: 2, label: BODY, length: 0.07050241770997576, volume: 0.18324439701173958, height: 0.5882352941176472}
- {id: 3, label: HEAD, length: 0.0780277793950092, volume: 0.11195304162219852, height: 0.7777777777777778}
- {id: 4, label: LEG_A, length: 0.2395813069640333, volume: 0.24898612593383138, height: 0.2342497136311569}
- {id: 5, label: ARM_A, length: 0.18257457773935204, volume: 0.09445037353255069,
  height: 0.8410652920962198}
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
