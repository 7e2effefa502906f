id: syn-3944
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3090
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3090
nodes:
- {id: 0, label: LEG_B, length: 0.1653699312725112, volume: 0.08879355174206968, height: 0.2420634920634921}
- {id: 1, label: LEG_A, length: 0.19564704601867633, volume: 0.11830473218928755,
  height: 0.22962962962962968}
- {id: 2, label: LEG_A, length: 0.02428597182648236, volume: 0.011570462818512739,
  height: 0.00833333333333333}
- {id: 3, label: BODY_LEGS, length: 0.1662193959274914, volume: 0.4654186167446698,
  height: 0.6979423868312757}
- {id: 4, label: ARM_A, length: 0.1875685707152421, volume: 0.10036401456058242, height: 0.7827777777777777}
- {id: 5, label: ARM_B, length: 0.18105149601664555, volume: 0.09893395735829433,
  height: 0.8216666666666669}
- {id: 6, label: HEAD, length: 0.07985758822295085, volume: 0.11661466458658346, height: 0.9722222222222223}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
