id: syn-3605
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+squat+knee_raised_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: squat
  left_arm_pose: knee_raised_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.09553579343278543, volume: 0.10125789743297857,
  height: 0.6334635416666666}
- {id: 1, label: LEG_B, length: 0.23651006320382936, volume: 0.2740053503329729, height: 0.2533482142857142}
- {id: 2, label: LOWBODY, length: 0.05517299199432323, volume: 0.09192327394843193,
  height: 0.5868055555555557}
- {id: 3, label: BODY, length: 0.028608293142940413, volume: 0.039330639194034955,
  height: 0.7177083333333332}
- {id: 4, label: LEG_A, length: 0.2430078640582276, volume: 0.2658660140019353, height: 0.2503720238095237}
- {id: 5, label: HEAD_UPARM, length: 0.08528806756247802, volume: 0.14400364277989647,
  height: 0.8749999999999999}
- {id: 6, label: ARM_A, length: 0.1791495704129236, volume: 0.0821902214127156, height: 0.6882697044334977}
- {id: 7, label: UNLABELED, length: 0.03883679508271471, volume: 0.0009106949741021119,
  height: 0.4745535714285714}
- {id: 8, label: UNLABELED, length: 0.03789056110977776, volume: 0.000512265922932438,
  height: 0.4760044642857144}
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
- [6, 8]
- [7, 8]
