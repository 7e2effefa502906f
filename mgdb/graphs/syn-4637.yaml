id: syn-4637
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 285
nodes:
- {id: 0, label: UNLABELED, length: 0.01516107225379696, volume: 0.00029515938606847696,
  height: 0.53125}
- {id: 1, label: UNLABELED, length: 0.026531067196087377, volume: 0.0014020070838252656,
  height: 0.5425}
- {id: 2, label: LOWARM_A, length: 0.11231014021786143, volume: 0.10411747343565524,
  height: 0.6532894736842104}
- {id: 3, label: BODY_LEGS, length: 0.30529773703560764, volume: 0.1694952774498229,
  height: 0.15016666666666664}
- {id: 4, label: BODY_LEGS, length: 0.18622201358964388, volume: 0.372491145218418,
  height: 0.5122474747474747}
- {id: 5, label: BODY, length: 0.06522075096135686, volume: 0.08139020070838253, height: 0.7695833333333334}
- {id: 6, label: HEAD_UPARM, length: 0.09040371848658954, volume: 0.17244687131050768,
  height: 0.9184523809523811}
- {id: 7, label: ARM_A, length: 0.19885350025905632, volume: 0.09836186540731995,
  height: 0.8623611111111111}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
