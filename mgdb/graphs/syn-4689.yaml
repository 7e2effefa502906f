id: syn-4689
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1545
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1545
nodes:
- {id: 0, label: LEG_B, length: 0.23545325002047363, volume: 0.2107537909310673, height: 0.2439963937382182}
- {id: 1, label: BODY, length: 0.08296930777431927, volume: 0.19778770786023, height: 0.6448014279339582}
- {id: 2, label: LOWBODY, length: 0.011782608510109076, volume: 0.0158962713354333,
  height: 0.5274431057563588}
- {id: 3, label: ARM_B, length: 0.1387218012001378, volume: 0.10680536224452421, height: 0.7043172690763053}
- {id: 4, label: HEAD, length: 0.09222694260358207, volume: 0.1321514907332796, height: 0.8849397590361445}
- {id: 5, label: LEG_A, length: 0.051039701522553646, volume: 0.0343564574023881,
  height: 0.4638554216867471}
- {id: 6, label: LEG_A, length: 0.21980922593353702, volume: 0.1952970478353234, height: 0.24882137244630695}
- {id: 7, label: ARM_A, length: 0.13107913500297821, volume: 0.10490073987253681,
  height: 0.695421686746988}
- {id: 8, label: UNLABELED, length: 0.03691802743230941, volume: 0.0020511317852171997,
  height: 0.5938037865748709}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 7]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 7]
- [5, 6]
