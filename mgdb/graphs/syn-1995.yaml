id: syn-1995
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: UNLABELED, length: 0.027568070928258626, volume: 0.0013404825737265416,
  height: 0.6824324324324325}
- {id: 1, label: UNLABELED, length: 0.023431144991372957, volume: 0.0012447338184603603,
  height: 0.6824324324324325}
- {id: 2, label: ARM_B, length: 0.2165122381456313, volume: 0.0929720413634623, height: 0.7977332170880558}
- {id: 3, label: BODY, length: 0.015983854415532003, volume: 0.011298353121409423,
  height: 0.7837837837837838}
- {id: 4, label: HEAD, length: 0.10349343912565233, volume: 0.11853695901953276, height: 0.8986486486486487}
- {id: 5, label: BODY_LEGS, length: 0.3926440129770411, volume: 0.6751244733818461,
  height: 0.37252252252252255}
- {id: 6, label: ARM_A, length: 0.2203672394165116, volume: 0.09948295672156264, height: 0.8534628378378378}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
