id: syn-3751
topology: BODY_LEGS+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 30
nodes:
- {id: 0, label: LEG_B, length: 0.2092187820110295, volume: 0.10469543147208121, height: 0.17050691244239627}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.3370711852563028, volume: 0.3168781725888325,
  height: 0.8825265643447462}
- {id: 2, label: BODY_LEGS, length: 0.211172187434628, volume: 0.47538071065989845,
  height: 0.5714285714285714}
- {id: 3, label: LEG_A, length: 0.24253784529803968, volume: 0.10304568527918781,
  height: 0.1597796143250689}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [2, 3]
