id: syn-4277
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.19639465922407406, volume: 0.09821666223050307,
  height: 0.806899641577061}
- {id: 1, label: HEAD, length: 0.08514210727278984, volume: 0.13747671014107, height: 0.9027777777777778}
- {id: 2, label: LEG_B, length: 0.23756200496286284, volume: 0.23422943838168753,
  height: 0.27810077519379844}
- {id: 3, label: UNLABELED, length: 0.01311389329371142, volume: 0.007718924673941975,
  height: 0.7916666666666666}
- {id: 4, label: BODY, length: 0.08446395816181951, volume: 0.18299174873569338, height: 0.6736111111111112}
- {id: 5, label: LEG_A, length: 0.2563391547471968, volume: 0.24447697631088636, height: 0.25996376811594196}
- {id: 6, label: ARM_A, length: 0.12698422233754567, volume: 0.09488953952621773,
  height: 0.6984126984126985}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
