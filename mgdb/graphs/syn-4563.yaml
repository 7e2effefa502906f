id: syn-4563
topology: ARM+BODY+BODY_ARM+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 735
nodes:
- {id: 0, label: UNLABELED, length: 0.06485711964609908, volume: 0.007014201593349498,
  height: 0.15142857142857147}
- {id: 1, label: BODY_LEGS, length: 0.20560163109898985, volume: 0.06503290613093177,
  height: 0.06706349206349206}
- {id: 2, label: LEG_B, length: 0.11084519353289576, volume: 0.09248354693453413,
  height: 0.3071428571428572}
- {id: 3, label: BODY_LEGS, length: 0.07649975571564338, volume: 0.18609282992726014,
  height: 0.5142857142857143}
- {id: 4, label: LEG_A, length: 0.12164295416635161, volume: 0.11387253204018012,
  height: 0.29285714285714287}
- {id: 5, label: UNLABELED, length: 0.027381433172202242, volume: 0.0022514721163837898,
  height: 0.5542857142857144}
- {id: 6, label: BODY, length: 0.05451720286016906, volume: 0.06953585036369934, height: 0.6642857142857144}
- {id: 7, label: BODY_ARM, length: 0.10303631345175715, volume: 0.1235711811569103,
  height: 0.6330357142857143}
- {id: 8, label: UNLABELED, length: 0.030986267236845038, volume: 0.0017319016279875306,
  height: 0.5428571428571429}
- {id: 9, label: ARM_A, length: 0.08597805550501243, volume: 0.09456182888811915,
  height: 0.7204081632653059}
- {id: 10, label: HEAD_BODY_UPARMS, length: 0.11865407361403428, volume: 0.2438517492206443,
  height: 0.8642857142857141}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [3, 7]
- [5, 7]
- [5, 8]
- [6, 7]
- [6, 9]
- [6, 10]
- [7, 8]
- [9, 10]
