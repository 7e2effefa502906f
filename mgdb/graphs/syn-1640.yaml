id: syn-1640
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02114417382789352, volume: 0.0009298618490967056,
  height: 0.9577922077922079}
- {id: 1, label: ARM_B, length: 0.1824771422524876, volume: 0.09086078639744953, height: 0.8926127635805052}
- {id: 2, label: UNLABELED, length: 0.022753455988852932, volume: 0.0013283740701381512,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.2532274222433505, volume: 0.23817747077577048, height: 0.2631857937980387}
- {id: 4, label: LOWBODY, length: 0.06009451064562071, volume: 0.14187035069075452,
  height: 0.6493506493506493}
- {id: 5, label: BODY, length: 0.03325150936276985, volume: 0.04742295430393199, height: 0.7611832611832611}
- {id: 6, label: HEAD_UPARM, length: 0.08324796367655608, volume: 0.1627258235919235,
  height: 0.9023268398268398}
- {id: 7, label: LEG_A, length: 0.24955617091167406, volume: 0.22821466524973436,
  height: 0.2631857937980387}
- {id: 8, label: ARM_A, length: 0.0942476510907948, volume: 0.08846971307120086, height: 0.7135642135642136}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 8]
