id: syn-4331
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 690
nodes:
- {id: 0, label: LEG_A, length: 0.02723306613329248, volume: 0.013472676907579955,
  height: 0.028947368421052635}
- {id: 1, label: LEG_B, length: 0.15061383576577628, volume: 0.09229413246033745,
  height: 0.21052631578947364}
- {id: 2, label: UNLABELED, length: 0.018750152476784663, volume: 0.00528834046839587,
  height: 0.04276315789473684}
- {id: 3, label: LEG_A, length: 0.1514541332213802, volume: 0.07844371694787207, height: 0.20394736842105263}
- {id: 4, label: LEG_B, length: 0.032130678616389644, volume: 0.01687232435154873,
  height: 0.015350877192982459}
- {id: 5, label: BODY_LEGS, length: 0.20897537454671075, volume: 0.45492319315034,
  height: 0.5728824013157895}
- {id: 6, label: ARM_B, length: 0.16773153608852412, volume: 0.11294384286074037,
  height: 0.6964827935222672}
- {id: 7, label: HEAD_UPARM, length: 0.09796982224146104, volume: 0.14492571140770585,
  height: 0.9006990131578948}
- {id: 8, label: ARM_A, length: 0.14514140090968086, volume: 0.08083606144547972,
  height: 0.6867523923444977}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 8]
