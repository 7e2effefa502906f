id: syn-1620
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l+reach_side_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
  left_arm_pose: reach_side_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18839008080385813, volume: 0.09164273013267679,
  height: 0.7335271317829456}
- {id: 1, label: BODY, length: 0.09526398186720059, volume: 0.22349883736834905, height: 0.5809393524851801}
- {id: 2, label: UNLABELED, length: 0.01333187312112868, volume: 0.009984954178634934,
  height: 0.686046511627907}
- {id: 3, label: HEAD, length: 0.08690778376803351, volume: 0.10942415538230064, height: 0.7848837209302325}
- {id: 4, label: LEG_B, length: 0.22437626720690937, volume: 0.23211598960470525,
  height: 0.2377861907337299}
- {id: 5, label: ARM_A, length: 0.14796858471951846, volume: 0.085897961975106, height: 0.8488372093023255}
- {id: 6, label: LEG_A, length: 0.24376142851335128, volume: 0.24743537135822732,
  height: 0.2244763318489196}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
