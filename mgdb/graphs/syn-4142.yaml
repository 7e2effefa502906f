id: syn-4142
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 60
nodes:
- {id: 0, label: UNLABELED, length: 0.03963003169905354, volume: 0.00435126582278481,
  height: 0.7124060150375939}
- {id: 1, label: ARM_B, length: 0.17399336710557425, volume: 0.10706751054852322,
  height: 0.7804276315789473}
- {id: 2, label: BODY_LEGS, length: 0.1327803618992652, volume: 0.3639240506329114,
  height: 0.6052631578947368}
- {id: 3, label: BODY, length: 0.012289354128642092, volume: 0.011603375527426161,
  height: 0.7763157894736842}
- {id: 4, label: HEAD, length: 0.07491828785794026, volume: 0.11431962025316457, height: 0.894736842105263}
- {id: 5, label: LEG_B, length: 0.17590306535796177, volume: 0.1565137130801688, height: 0.23026315789473684}
- {id: 6, label: LEG_A, length: 0.21702087844181248, volume: 0.1472837552742616, height: 0.2236842105263158}
- {id: 7, label: ARM_A, length: 0.17346465350975046, volume: 0.09493670886075951,
  height: 0.8850877192982453}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 7]
- [5, 6]
