id: syn-3221
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.021634183078831165, volume: 0.0005890148726255338,
  height: 0.9907407407407408}
- {id: 1, label: UNLABELED, length: 0.01759525949068699, volume: 0.001914298336032985,
  height: 0.9583333333333331}
- {id: 2, label: UNLABELED, length: 0.016091430388029477, volume: 0.001030776027094684,
  height: 0.9386574074074073}
- {id: 3, label: ARM_B, length: 0.16965392219600808, volume: 0.09910175231924606,
  height: 0.7605528322440087}
- {id: 4, label: LEG_B, length: 0.21997195666052546, volume: 0.2712413488440583, height: 0.22577519379844954}
- {id: 5, label: BODY, length: 0.06237661411091953, volume: 0.1592548961861287, height: 0.53515625}
- {id: 6, label: HEAD, length: 0.0869207124145551, volume: 0.11684582535709027, height: 0.7774122807017543}
- {id: 7, label: LEG_A, length: 0.22830149395525245, volume: 0.2601973199823296, height: 0.2196969696969696}
- {id: 8, label: ARM_A, length: 0.1774544277051916, volume: 0.0898247680753939, height: 0.7490354938271607}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
