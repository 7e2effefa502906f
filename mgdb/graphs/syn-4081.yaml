id: syn-4081
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 60
nodes:
- {id: 0, label: LEG_B, length: 0.2624422070714262, volume: 0.13782051282051283, height: 0.20772476468679002}
- {id: 1, label: HEAD_UPARM, length: 0.10005626597745418, volume: 0.16756410256410256,
  height: 0.8987341772151898}
- {id: 2, label: BODY_LEGS, length: 0.20397401941296645, volume: 0.44884615384615384,
  height: 0.6202531645569619}
- {id: 3, label: LEG_A, length: 0.2679655007487971, volume: 0.14038461538461539, height: 0.21052631578947362}
- {id: 4, label: ARM_A, length: 0.16556200678935615, volume: 0.10538461538461538,
  height: 0.7295742232451089}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
