id: syn-4466
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_B, length: 0.16102496276188616, volume: 0.09092023036392599,
  height: 0.6735159817351597}
- {id: 1, label: HEAD, length: 0.10788954555714769, volume: 0.14128170567332435, height: 0.8972602739726028}
- {id: 2, label: UNLABELED, length: 0.015258441994579229, volume: 0.004901360127435364,
  height: 0.7808219178082191}
- {id: 3, label: BODY_LEGS, length: 0.21338967213675053, volume: 0.4424702855042274,
  height: 0.5616438356164384}
- {id: 4, label: LEG_B, length: 0.183912625753755, volume: 0.11309888494057099, height: 0.17808219178082188}
- {id: 5, label: ARM_A, length: 0.1540705324502875, volume: 0.10513417473348854, height: 0.6706372840976771}
- {id: 6, label: LEG_A, length: 0.1644542193455939, volume: 0.10219335865702732, height: 0.19863013698630136}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
