id: syn-4433
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2880
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2880
nodes:
- {id: 0, label: UNLABELED, length: 0.026699820848222658, volume: 0.001352813852813853,
  height: 0.8051282051282052}
- {id: 1, label: UNLABELED, length: 0.02069917304551039, volume: 0.002976190476190476,
  height: 0.7788461538461537}
- {id: 2, label: UNLABELED, length: 0.016244394358234538, volume: 0.000946969696969697,
  height: 0.7788461538461539}
- {id: 3, label: ARM_A, length: 0.08102471749442305, volume: 0.07711038961038962,
  height: 0.7333333333333334}
- {id: 4, label: LOWBODY, length: 0.06799387349210165, volume: 0.16152597402597402,
  height: 0.6346153846153846}
- {id: 5, label: LEG_B, length: 0.2398781208052546, volume: 0.24134199134199133, height: 0.2762237762237761}
- {id: 6, label: ARM_B, length: 0.1883547472435695, volume: 0.09821428571428571, height: 0.8717948717948718}
- {id: 7, label: BODY, length: 0.015835460127019065, volume: 0.010957792207792208,
  height: 0.7371794871794871}
- {id: 8, label: LEG_A, length: 0.2524101627669349, volume: 0.25054112554112556, height: 0.26421404682274235}
- {id: 9, label: HEAD_UPARM, length: 0.09085952981872984, volume: 0.15503246753246752,
  height: 0.858974358974359}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 8]
- [6, 7]
- [6, 9]
- [7, 9]
