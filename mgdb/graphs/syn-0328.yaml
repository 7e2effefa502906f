id: syn-0328
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.03211647156804194, volume: 0.001069682151589242,
  height: 0.7892156862745098}
- {id: 1, label: ARM_B, length: 0.16029239963335343, volume: 0.1023838630806846, height: 0.6405228758169934}
- {id: 2, label: LEG_B, length: 0.16682678545085292, volume: 0.1220965770171149, height: 0.16486928104575166}
- {id: 3, label: LOWBODY, length: 0.07357812294483627, volume: 0.058068459657701715,
  height: 0.39109477124183}
- {id: 4, label: LEG_A, length: 0.045364314856624614, volume: 0.11308068459657701,
  height: 0.3511204481792718}
- {id: 5, label: LOWBODY, length: 0.07133582798428804, volume: 0.140739608801956,
  height: 0.4986425339366516}
- {id: 6, label: BODY, length: 0.013396864239002474, volume: 0.01039119804400978,
  height: 0.6029411764705882}
- {id: 7, label: HEAD, length: 0.0777822333827067, volume: 0.10895476772616136, height: 0.7205882352941178}
- {id: 8, label: ARM_A, length: 0.14733655387894776, volume: 0.0895476772616137, height: 0.8088235294117647}
- {id: 9, label: LEG_A, length: 0.21197042606134586, volume: 0.2536674816625917, height: 0.2054179566563467}
edges:
- [0, 1]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 9]
- [4, 5]
- [4, 9]
- [5, 6]
- [5, 9]
- [6, 7]
- [6, 8]
- [7, 8]
