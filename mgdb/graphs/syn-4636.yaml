id: syn-4636
topology: ARM+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2445
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2445
nodes:
- {id: 0, label: LEG_B, length: 0.060206461610120034, volume: 0.10421467330706904,
  height: 0.49957805907173003}
- {id: 1, label: UNLABELED, length: 0.012118549907601894, volume: 0.006764290492826878,
  height: 0.569620253164557}
- {id: 2, label: LEG_A, length: 0.26309117928341674, volume: 0.22552590500260164,
  height: 0.27821168866145984}
- {id: 3, label: BODY, length: 0.06707198042895328, volume: 0.08503679476696648, height: 0.6582278481012658}
- {id: 4, label: LOWARM_A, length: 0.10656252494873265, volume: 0.09276741247305433,
  height: 0.6306775874906924}
- {id: 5, label: ARM_A, length: 0.1674240728196702, volume: 0.12621720062439604, height: 0.5904263058344246}
- {id: 6, label: LEG_A, length: 0.20777284308142602, volume: 0.1113506281126886, height: 0.19908949589162783}
- {id: 7, label: HEAD_BODY_UPARMS, length: 0.1157523879200791, volume: 0.24812309522039694,
  height: 0.8670886075949369}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
