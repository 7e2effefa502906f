id: syn-4693
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2265
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2265
nodes:
- {id: 0, label: LEG_A, length: 0.2362900057266767, volume: 0.22718917726637744, height: 0.26506024096385544}
- {id: 1, label: BODY, length: 0.10061733462238519, volume: 0.20910227189177266, height: 0.6391883322764744}
- {id: 2, label: LEG_B, length: 0.23357655306895325, volume: 0.2262333651937357, height: 0.2653279785809906}
- {id: 3, label: ARM_A, length: 0.1966299537188099, volume: 0.10374237188442025, height: 0.8564543889845095}
- {id: 4, label: HEAD_UPARM, length: 0.08504577593182916, volume: 0.14506286302477758,
  height: 0.8606927710843374}
- {id: 5, label: ARM_B, length: 0.14784037693134588, volume: 0.08866995073891625,
  height: 0.7678405931417979}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
