id: syn-0752
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l+reach_side_l+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
  left_arm_pose: reach_side_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: UNLABELED, length: 0.016177097165264918, volume: 0.0007822103028271314,
  height: 0.4315476190476191}
- {id: 1, label: UNLABELED, length: 0.025264134059071096, volume: 0.002681863895407308,
  height: 0.4107142857142857}
- {id: 2, label: ARM_B, length: 0.16153682826858423, volume: 0.11174432897530451,
  height: 0.5911330049261084}
- {id: 3, label: HEAD, length: 0.07278637810192527, volume: 0.11375572689685999, height: 0.7735042735042735}
- {id: 4, label: LOWBODY, length: 0.08785110597625352, volume: 0.21566655492233766,
  height: 0.5714285714285714}
- {id: 5, label: BODY, length: 0.014430310756592468, volume: 0.01095094423957984,
  height: 0.6812169312169312}
- {id: 6, label: LEG_B, length: 0.23150717698687676, volume: 0.2214772600290535, height: 0.2380952380952381}
- {id: 7, label: ARM_A, length: 0.15195627491964891, volume: 0.0794502179014415, height: 0.8510378510378512}
- {id: 8, label: LEG_A, length: 0.2384906937657828, volume: 0.2434908928371885, height: 0.22910052910052905}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 7]
- [6, 8]
