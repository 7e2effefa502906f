id: syn-0635
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1904045568978284, volume: 0.12126808248691903, height: 0.5867446393762182}
- {id: 1, label: LEG_B, length: 0.1384469302059685, volume: 0.07869087924489586, height: 0.17032163742690062}
- {id: 2, label: LEG_A, length: 0.08362571405440979, volume: 0.16856468657022675,
  height: 0.41430499325236164}
- {id: 3, label: BODY, length: 0.07355187778243637, volume: 0.15748435416025444, height: 0.5889724310776943}
- {id: 4, label: HEAD, length: 0.0917779663536113, volume: 0.12249923053247153, height: 0.8673245614035089}
- {id: 5, label: LEG_A, length: 0.23178485791068285, volume: 0.25279573202010874,
  height: 0.26315789473684215}
- {id: 6, label: ARM_A, length: 0.19040809679506274, volume: 0.09869703498512362,
  height: 0.8064692982456141}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
