id: syn-3664
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.1823486920889068, volume: 0.11033955158006237, height: 0.6341372912801485}
- {id: 1, label: BODY, length: 0.05833849810322033, volume: 0.11987288883657975, height: 0.4805194805194805}
- {id: 2, label: UNLABELED, length: 0.011807501476137933, volume: 0.002765844759606897,
  height: 0.5714285714285714}
- {id: 3, label: HEAD, length: 0.09835210826522231, volume: 0.12699346789854643, height: 0.6948051948051949}
- {id: 4, label: LEG_B, length: 0.2152373662477952, volume: 0.25798858353439647, height: 0.2030408615774469}
- {id: 5, label: ARM_A, length: 0.20116128443697298, volume: 0.10427823221326428,
  height: 0.8095238095238093}
- {id: 6, label: LEG_A, length: 0.23275454938174442, volume: 0.2777614311775437, height: 0.2111144669284203}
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
