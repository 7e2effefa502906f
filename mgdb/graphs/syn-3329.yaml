id: syn-3329
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.19618908874247415, volume: 0.12506709608158886,
  height: 0.6971153846153849}
- {id: 1, label: LEG_B, length: 0.24830954319130719, volume: 0.24810639947515956,
  height: 0.26729166666666665}
- {id: 2, label: BODY, length: 0.08454294531480695, volume: 0.18166636846185963, height: 0.5833333333333333}
- {id: 3, label: HEAD_UPARM, length: 0.1668580014261241, volume: 0.2325997495079621,
  height: 0.8167824074074075}
- {id: 4, label: LEG_A, length: 0.24830954319130716, volume: 0.21065187570823643,
  height: 0.24499999999999994}
- {id: 5, label: UNLABELED, length: 0.017428802155818792, volume: 0.0005367686527106818,
  height: 0.982638888888889}
- {id: 6, label: UNLABELED, length: 0.01872200692752458, volume: 0.0006560505755352777,
  height: 0.982638888888889}
- {id: 7, label: UNLABELED, length: 0.01964006905063707, volume: 0.0007156915369475757,
  height: 0.9670138888888888}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [5, 6]
- [5, 7]
- [6, 7]
