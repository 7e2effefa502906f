id: syn-0329
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.15170069614724588, volume: 0.10841856805664832,
  height: 0.5948660714285714}
- {id: 1, label: HEAD, length: 0.07833464747976195, volume: 0.1081038552321007, height: 0.779124149659864}
- {id: 2, label: BODY, length: 0.10184776274238444, volume: 0.22077104642014161, height: 0.5842086834733894}
- {id: 3, label: LEG_B, length: 0.2397511374636319, volume: 0.23493312352478363, height: 0.3480576441102758}
- {id: 4, label: ARM_A, length: 0.16737179401305402, volume: 0.08528717545239968,
  height: 0.8508470695970696}
- {id: 5, label: LEG_A, length: 0.2609939621539216, volume: 0.24248623131392605, height: 0.22777777777777775}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
