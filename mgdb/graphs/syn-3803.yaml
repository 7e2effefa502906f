id: syn-3803
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1620
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1620
nodes:
- {id: 0, label: ARM_A, length: 0.14434907614670944, volume: 0.11231884057971016,
  height: 0.651973684210526}
- {id: 1, label: LEG_A, length: 0.3131993162845176, volume: 0.23913043478260873, height: 0.26577081000373254}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.16075648503869366, volume: 0.2669915042478761,
  height: 0.8486842105263157}
- {id: 3, label: BODY_ARM, length: 0.06956684880831578, volume: 0.1373063468265867,
  height: 0.637280701754386}
- {id: 4, label: LEG_B, length: 0.3121282737217635, volume: 0.2442528735632184, height: 0.2715484363081615}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
