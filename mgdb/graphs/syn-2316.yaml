id: syn-2316
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r+t_pose+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
  left_arm_pose: t_pose
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17459532648152828, volume: 0.1140488460676675, height: 0.6871794871794873}
- {id: 1, label: LEG_B, length: 0.24516154695282844, volume: 0.24027186496377625,
  height: 0.40364265364265367}
- {id: 2, label: BODY, length: 0.07139109430759061, volume: 0.17335125849578015, height: 0.666951566951567}
- {id: 3, label: HEAD, length: 0.0901958563937515, volume: 0.12457987900515348, height: 0.8903133903133903}
- {id: 4, label: ARM_A, length: 0.1842412612594465, volume: 0.11083725446261858, height: 0.8416289592760182}
- {id: 5, label: LEG_A, length: 0.23441491460485464, volume: 0.23691089700500412,
  height: 0.2701400254591743}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
