id: syn-2813
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17419610564238452, volume: 0.10184226868143242,
  height: 0.7146341463414634}
- {id: 1, label: LEG_B, length: 0.23725548702515334, volume: 0.24756779134754714,
  height: 0.41047671840354766}
- {id: 2, label: BODY, length: 0.0745801665299393, volume: 0.18474435934589115, height: 0.6836441893830705}
- {id: 3, label: HEAD, length: 0.08227362654478595, volume: 0.11312357689919274, height: 0.9017216642754663}
- {id: 4, label: LEG_A, length: 0.2617883499521936, volume: 0.25326019457669224, height: 0.27059364933271973}
- {id: 5, label: ARM_A, length: 0.1699062643055434, volume: 0.09946180914924448, height: 0.7146341463414634}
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
