id: syn-1268
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c5
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.022376031110347427, volume: 0.0004968532626697582,
  height: 0.984375}
- {id: 1, label: UNLABELED, length: 0.011188015555173706, volume: 0.0009937065253395165,
  height: 0.96875}
- {id: 2, label: UNLABELED, length: 0.01621691378932294, volume: 0.0004968532626697582,
  height: 0.9765625}
- {id: 3, label: ARM_B, length: 0.14031581035911528, volume: 0.10044716793640279,
  height: 0.7686491935483872}
- {id: 4, label: LEG_B, length: 0.18087089542369011, volume: 0.2724412056972508, height: 0.21860923423423426}
- {id: 5, label: LOWBODY, length: 0.04806191778424587, volume: 0.0948161642928122,
  height: 0.5373263888888888}
- {id: 6, label: UNLABELED, length: 0.012238934624983874, volume: 0.0033123550844650555,
  height: 0.6371527777777778}
- {id: 7, label: HEAD, length: 0.07046989383234821, volume: 0.11576681020205368, height: 0.7727864583333334}
- {id: 8, label: LOWBODY, length: 0.053980071582671686, volume: 0.03287512421331567,
  height: 0.4981060606060606}
- {id: 9, label: LOWBODY, length: 0.05505427901461375, volume: 0.027326929446836706,
  height: 0.5708333333333333}
- {id: 10, label: LEG_A, length: 0.1654797579686388, volume: 0.19335872805564758,
  height: 0.20159313725490194}
- {id: 11, label: BODY, length: 0.06280591035355351, volume: 0.03494534614110633,
  height: 0.5965544871794871}
- {id: 12, label: LOWARM_A, length: 0.04755858071895318, volume: 0.05688969857568733,
  height: 0.45052083333333326}
- {id: 13, label: ARM_A, length: 0.06976114474852212, volume: 0.056227227558794314,
  height: 0.6610863095238095}
- {id: 14, label: UNLABELED, length: 0.011188015555173713, volume: 0.0011593242795627692,
  height: 0.5052083333333333}
- {id: 15, label: UNLABELED, length: 0.03243382757864588, volume: 0.008446505465385891,
  height: 0.5625}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 8]
- [4, 10]
- [4, 12]
- [5, 6]
- [5, 8]
- [5, 10]
- [5, 12]
- [6, 7]
- [6, 9]
- [6, 11]
- [6, 13]
- [7, 9]
- [7, 11]
- [7, 13]
- [8, 10]
- [8, 12]
- [8, 14]
- [8, 15]
- [9, 11]
- [9, 12]
- [9, 13]
- [9, 14]
- [10, 12]
- [11, 13]
- [11, 15]
- [12, 14]
- [13, 15]
- [14, 15]
