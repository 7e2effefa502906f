id: syn-1898
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l+t_pose+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
  left_arm_pose: t_pose
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.19113189421344742, volume: 0.10825191061236336,
  height: 0.7811885084612358}
- {id: 1, label: LEG_B, length: 0.263679008627991, volume: 0.2573280448872981, height: 0.2643239113827349}
- {id: 2, label: BODY, length: 0.0799395688904848, volume: 0.17219696236819196, height: 0.6826298701298701}
- {id: 3, label: HEAD, length: 0.07605232323195749, volume: 0.11811937699525976, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.22711139784601886, volume: 0.23488439585953375,
  height: 0.45708639186900063}
- {id: 5, label: ARM_A, length: 0.16208580719010043, volume: 0.10921930927735321,
  height: 0.8475935828877007}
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
