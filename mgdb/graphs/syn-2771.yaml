id: syn-2771
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat+rest+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
  left_arm_pose: rest
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11183236201064604, volume: 0.09889999999999999,
  height: 0.646875}
- {id: 1, label: LEG_B, length: 0.25651283093271926, volume: 0.25939999999999996,
  height: 0.24558423913043476}
- {id: 2, label: LOWBODY, length: 0.07196177899731541, volume: 0.1589, height: 0.6015625}
- {id: 3, label: BODY, length: 0.021014745699600657, volume: 0.025099999999999997,
  height: 0.7434895833333333}
- {id: 4, label: LEG_A, length: 0.26299942131464576, volume: 0.2505, height: 0.24456521739130427}
- {id: 5, label: HEAD_UPARM, length: 0.07625095533238695, volume: 0.13019999999999998,
  height: 0.8899305555555556}
- {id: 6, label: ARM_A, length: 0.17518176168979485, volume: 0.07579999999999999,
  height: 0.6925223214285715}
- {id: 7, label: UNLABELED, length: 0.02424614402289109, volume: 0.0012, height: 0.5325520833333333}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
