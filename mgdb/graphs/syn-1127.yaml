id: syn-1127
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat+arm_raised_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
  left_arm_pose: arm_raised_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.09418655243392401, volume: 0.10755838285762115,
  height: 0.5149206349206348}
- {id: 1, label: LEG_B, length: 0.2561392961668071, volume: 0.2675985603080271, height: 0.20115830115830122}
- {id: 2, label: LOWBODY, length: 0.04983731741725712, volume: 0.07642085879300242,
  height: 0.4652380952380953}
- {id: 3, label: LEG_A, length: 0.25514892524896327, volume: 0.2611534276387377, height: 0.20000000000000004}
- {id: 4, label: ARM_A, length: 0.049224850560425276, volume: 0.08454005189587345,
  height: 0.5863945578231291}
- {id: 5, label: HEAD_UPARM, length: 0.08060937076157539, volume: 0.1299070896459362,
  height: 0.7282051282051283}
- {id: 6, label: BODY, length: 0.02827611352625654, volume: 0.026868669958985517,
  height: 0.6630952380952381}
- {id: 7, label: UNLABELED, length: 0.03207494314031979, volume: 0.006277726625931195,
  height: 0.7214285714285715}
- {id: 8, label: ARM_A, length: 0.15450263074447163, volume: 0.03967523227588516,
  height: 0.8363095238095237}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
