id: syn-2395
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.015226231321495094, volume: 0.0005242267655208567,
  height: 0.9111842105263156}
- {id: 1, label: UNLABELED, length: 0.01895870513524659, volume: 0.001797348910357223,
  height: 0.9122807017543858}
- {id: 2, label: ARM_B, length: 0.15581499766134205, volume: 0.10641803340073391,
  height: 0.8653962492437993}
- {id: 3, label: UNLABELED, length: 0.013929501006858701, volume: 0.00037444768965775487,
  height: 0.9210526315789473}
- {id: 4, label: UNLABELED, length: 0.021959143001244238, volume: 0.0010484535310417134,
  height: 0.9155701754385964}
- {id: 5, label: LOWBODY, length: 0.07801075389769686, volume: 0.1861753912978357,
  height: 0.6578947368421053}
- {id: 6, label: LEG_B, length: 0.23631893116466243, volume: 0.2451134576499663, height: 0.27302631578947373}
- {id: 7, label: BODY, length: 0.01860609501702806, volume: 0.014453680820789336,
  height: 0.7828947368421052}
- {id: 8, label: HEAD, length: 0.07900069305463227, volume: 0.13322848798022915, height: 0.9013157894736841}
- {id: 9, label: LEG_A, length: 0.22605924031944094, volume: 0.21186250280835767,
  height: 0.2763157894736841}
- {id: 10, label: ARM_A, length: 0.13611570842035287, volume: 0.09900396914551038,
  height: 0.6694736842105263}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [2, 7]
- [5, 6]
- [5, 7]
- [5, 9]
- [6, 9]
- [7, 8]
- [7, 10]
- [8, 10]
