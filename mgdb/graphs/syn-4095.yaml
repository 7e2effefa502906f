id: syn-4095
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.16084754777215948, volume: 0.11779607346421786,
  height: 0.7026421854008061}
- {id: 1, label: UNLABELED, length: 0.019880997863587945, volume: 0.004433185560481317,
  height: 0.5541125541125541}
- {id: 2, label: LEG_B, length: 0.021591870730088426, volume: 0.011019632678910703,
  height: 0.541125541125541}
- {id: 3, label: LOWBODY, length: 0.03012196060680007, volume: 0.05104496516782774,
  height: 0.5685425685425686}
- {id: 4, label: BODY, length: 0.06942738058981061, volume: 0.12564914502849905, height: 0.6827458256029684}
- {id: 5, label: UNLABELED, length: 0.013673935044113721, volume: 0.008613046231792274,
  height: 0.5844155844155844}
- {id: 6, label: BODY_LEGS, length: 0.09337687726516869, volume: 0.20443318556048132,
  height: 0.44805194805194803}
- {id: 7, label: HEAD_UPARM, length: 0.09429285602403027, volume: 0.16542115262824575,
  height: 0.8953399541634836}
- {id: 8, label: LEG_A, length: 0.14701808018581466, volume: 0.08891703609879671,
  height: 0.14733542319749215}
- {id: 9, label: LEG_A, length: 0.16810966379152537, volume: 0.08131728942368588,
  height: 0.1761904761904762}
- {id: 10, label: ARM_A, length: 0.10439494122757645, volume: 0.09170360987967069,
  height: 0.7063492063492063}
- {id: 11, label: LOWBODY, length: 0.024166314435333482, volume: 0.024825839138695377,
  height: 0.5974025974025975}
- {id: 12, label: LOWARM_A, length: 0.05309757446399093, volume: 0.024825839138695377,
  height: 0.5792207792207793}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 7]
- [0, 10]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [4, 10]
- [4, 11]
- [5, 6]
- [5, 11]
- [6, 8]
- [6, 9]
- [7, 10]
- [8, 9]
- [10, 11]
- [10, 12]
- [11, 12]
