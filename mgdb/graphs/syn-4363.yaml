id: syn-4363
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 780
nodes:
- {id: 0, label: ARM_A, length: 0.15171260847637935, volume: 0.10443376068376069,
  height: 0.8083950617283951}
- {id: 1, label: BODY, length: 0.08345906271247008, volume: 0.20245726495726496, height: 0.6733333333333333}
- {id: 2, label: UNLABELED, length: 0.01534071439812993, volume: 0.006009615384615385,
  height: 0.7881481481481482}
- {id: 3, label: HEAD, length: 0.08051593562036326, volume: 0.1153846153846154, height: 0.9060740740740739}
- {id: 4, label: ARM_B, length: 0.1633534806508251, volume: 0.08466880341880342, height: 0.8294814814814812}
- {id: 5, label: LEG_A, length: 0.24716869931990773, volume: 0.24252136752136755,
  height: 0.25741496598639463}
- {id: 6, label: LEG_B, length: 0.2584494988219246, volume: 0.24452457264957267, height: 0.2636111111111111}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
