id: syn-4134
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 240
nodes:
- {id: 0, label: LEG_A, length: 0.20346826649724842, volume: 0.1734952622447618, height: 0.30317460317460315}
- {id: 1, label: ARM_A, length: 0.18127548620367584, volume: 0.09608968370479117,
  height: 0.886200716845878}
- {id: 2, label: BODY, length: 0.1316196777592912, volume: 0.3399172561056987, height: 0.6672705314009661}
- {id: 3, label: LEG_B, length: 0.2111813074878476, volume: 0.18030161484051785, height: 0.25694444444444436}
- {id: 4, label: HEAD, length: 0.07360887475649824, volume: 0.10903509942613107, height: 0.9273504273504274}
- {id: 5, label: ARM_B, length: 0.19884638729543858, volume: 0.10116108367809958,
  height: 0.8164983164983165}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
