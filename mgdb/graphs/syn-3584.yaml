id: syn-3584
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.0504380866178306, volume: 0.03863905325443787,
  height: 0.7253333333333333}
- {id: 1, label: ARM_B, length: 0.17032985718097182, volume: 0.1327810650887574, height: 0.6899047619047619}
- {id: 2, label: BODY, length: 0.01998331958112978, volume: 0.01230769230769231, height: 0.7533333333333333}
- {id: 3, label: LEG_B, length: 0.22327270016708092, volume: 0.20485207100591718,
  height: 0.2506060606060606}
- {id: 4, label: UNLABELED, length: 0.008963400630013094, volume: 0.004497041420118344,
  height: 0.5111111111111111}
- {id: 5, label: LOWBODY, length: 0.06791580752716742, volume: 0.128698224852071,
  height: 0.6208333333333332}
- {id: 6, label: HEAD, length: 0.08897259412327371, volume: 0.12775147928994082, height: 0.8726666666666665}
- {id: 7, label: LEG_A, length: 0.2207426985880794, volume: 0.2368639053254438, height: 0.2763888888888889}
- {id: 8, label: ARM_A, length: 0.14938153558445313, volume: 0.11360946745562131,
  height: 0.6706666666666665}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
