id: syn-2685
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1739118925267484, volume: 0.09151614668856048, height: 0.8817663817663817}
- {id: 1, label: LEG_B, length: 0.24059620984707336, volume: 0.2596606458675424, height: 0.29083570750237414}
- {id: 2, label: BODY, length: 0.07216338949422436, volume: 0.19036672140120414, height: 0.7123397435897436}
- {id: 3, label: HEAD, length: 0.09882040575813196, volume: 0.11756978653530376, height: 0.9423076923076921}
- {id: 4, label: LEG_A, length: 0.24059620984707336, volume: 0.24926108374384234,
  height: 0.29083570750237414}
- {id: 5, label: ARM_A, length: 0.17391189252674846, volume: 0.09162561576354679,
  height: 0.8817663817663817}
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
