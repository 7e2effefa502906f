id: syn-3210
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.024614303578385975, volume: 0.0030256012412723035,
  height: 0.7970085470085468}
- {id: 1, label: ARM_B, length: 0.1408102870075089, volume: 0.08952676493405741, height: 0.8354700854700854}
- {id: 2, label: UNLABELED, length: 0.017130945268440088, volume: 0.0009309542280837858,
  height: 0.8044871794871794}
- {id: 3, label: BODY, length: 0.009998814441674385, volume: 0.0108611326609775, height: 0.782051282051282}
- {id: 4, label: HEAD, length: 0.07379264430092515, volume: 0.12040341349883629, height: 0.8974358974358974}
- {id: 5, label: LEG_B, length: 0.2214045471363383, volume: 0.25306439100077577, height: 0.27752136752136747}
- {id: 6, label: LOWBODY, length: 0.06409935954242596, volume: 0.1768037238169123,
  height: 0.6789173789173788}
- {id: 7, label: ARM_A, length: 0.1656135823228166, volume: 0.10046547711404187, height: 0.8525641025641023}
- {id: 8, label: LEG_A, length: 0.2164501899707952, volume: 0.24204809930178428, height: 0.2824149845426441}
- {id: 9, label: UNLABELED, length: 0.01465752032232257, volume: 0.0006206361520558572,
  height: 0.8525641025641024}
- {id: 10, label: UNLABELED, length: 0.01439684657320159, volume: 0.0003103180760279286,
  height: 0.8541666666666665}
- {id: 11, label: UNLABELED, length: 0.01086173182543463, volume: 0.000543056633048875,
  height: 0.8568376068376067}
- {id: 12, label: UNLABELED, length: 0.02616922770973064, volume: 0.0013964313421256788,
  height: 0.8435897435897435}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 6]
- [3, 7]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 9]
- [7, 11]
- [9, 11]
- [10, 11]
- [10, 12]
- [11, 12]
