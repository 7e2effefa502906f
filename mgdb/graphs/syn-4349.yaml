id: syn-4349
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_B, length: 0.2098733673576213, volume: 0.12088900308324768, height: 0.892596854622171}
- {id: 1, label: BODY_LEGS, length: 0.14458300878507815, volume: 0.3864337101747174,
  height: 0.5886075949367088}
- {id: 2, label: LEG_B, length: 0.1930569710689823, volume: 0.13386433710174717, height: 0.1972573839662447}
- {id: 3, label: BODY, length: 0.018868544446107208, volume: 0.030061664953751288,
  height: 0.7784810126582278}
- {id: 4, label: HEAD, length: 0.07841380617917248, volume: 0.11664953751284687, height: 0.8860759493670887}
- {id: 5, label: LEG_A, length: 0.20781258299624014, volume: 0.1434994861253854, height: 0.18208373904576428}
- {id: 6, label: ARM_A, length: 0.14739171916679836, volume: 0.06860226104830422,
  height: 0.8840506329113924}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
