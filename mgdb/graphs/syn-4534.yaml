id: syn-4534
topology: HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1095
nodes:
- {id: 0, label: LEG_A, length: 0.3807052737023461, volume: 0.24431867653461034, height: 0.2857142857142858}
- {id: 1, label: UNLABELED, length: 0.037660062556764504, volume: 0.009055289508053984,
  height: 0.028571428571428574}
- {id: 2, label: LEG_B, length: 0.29730843558206976, volume: 0.2301262516325642, height: 0.3}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.28432622815881964, volume: 0.5164997823247715,
  height: 0.7714285714285714}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [2, 3]
