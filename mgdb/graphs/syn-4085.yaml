id: syn-4085
topology: ARM+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 90
nodes:
- {id: 0, label: BODY_LEGS, length: 0.16503003630471796, volume: 0.1964217252396166,
  height: 0.6815134099616859}
- {id: 1, label: BODY, length: 0.09628322214413938, volume: 0.19744408945686898, height: 0.6673976608187133}
- {id: 2, label: HEAD, length: 0.06763136029349749, volume: 0.1076038338658147, height: 0.9087301587301587}
- {id: 3, label: LEG_A, length: 0.2217103389445397, volume: 0.17635782747603831, height: 0.24479166666666666}
- {id: 4, label: UNLABELED, length: 0.013945686104634827, volume: 0.0038338658146964853,
  height: 0.5277777777777778}
- {id: 5, label: ARM_A, length: 0.16233873129925386, volume: 0.12293929712460062,
  height: 0.7031893004115226}
- {id: 6, label: LEG_A, length: 0.21609020682748062, volume: 0.15603833865814695,
  height: 0.26315789473684215}
- {id: 7, label: LEG_B, length: 0.030915030278711595, volume: 0.034888178913738015,
  height: 0.527777777777778}
- {id: 8, label: UNLABELED, length: 0.02605538780302467, volume: 0.004472843450479233,
  height: 0.513888888888889}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 6]
- [4, 7]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 8]
