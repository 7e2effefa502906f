id: syn-4347
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: '13_26:30'
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.19455049202091668, volume: 0.11202572347266881,
  height: 0.8477272727272728}
- {id: 1, label: LEG_B, length: 0.18771382500718048, volume: 0.13710610932475883,
  height: 0.20112612612612607}
- {id: 2, label: BODY_LEGS, length: 0.14178376112543586, volume: 0.4034726688102894,
  height: 0.605952380952381}
- {id: 3, label: UNLABELED, length: 0.015010515344398663, volume: 0.007717041800643087,
  height: 0.7875}
- {id: 4, label: HEAD, length: 0.08105935494059528, volume: 0.1062379421221865, height: 0.8999999999999999}
- {id: 5, label: LEG_A, length: 0.20286249220297833, volume: 0.1512540192926045, height: 0.20213963963963957}
- {id: 6, label: ARM_A, length: 0.17701955935849467, volume: 0.08218649517684888,
  height: 0.8473484848484848}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
