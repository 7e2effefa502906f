id: syn-2337
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17641340229890054, volume: 0.10978269042785171,
  height: 0.722822822822823}
- {id: 1, label: LOWBODY, length: 0.06702343484252957, volume: 0.17813369426272654,
  height: 0.5722222222222222}
- {id: 2, label: LEG_B, length: 0.23678883457748648, volume: 0.24355214677795323,
  height: 0.22962962962962966}
- {id: 3, label: BODY, length: 0.01881830063443478, volume: 0.01646740356417776, height: 0.6722222222222222}
- {id: 4, label: HEAD, length: 0.08402809696628205, volume: 0.12203925107150915, height: 0.777124183006536}
- {id: 5, label: LEG_A, length: 0.23678883457748642, volume: 0.23264907135874877,
  height: 0.22962962962962966}
- {id: 6, label: ARM_A, length: 0.18013909610288006, volume: 0.09737574253703286,
  height: 0.8535353535353535}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
