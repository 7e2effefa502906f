id: syn-4088
topology: BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 180
nodes:
- {id: 0, label: HEAD_UPARMS_BODY, length: 0.09959081606506667, volume: 0.1930468845635941,
  height: 0.8864197530864196}
- {id: 1, label: BODY_ARM, length: 0.09406298420937917, volume: 0.19365895458440446,
  height: 0.6601388888888889}
- {id: 2, label: LEG_B, length: 0.2502756836589644, volume: 0.1667278736687477, height: 0.24984126984126975}
- {id: 3, label: LEG_A, length: 0.09673922244831434, volume: 0.09266740115069164,
  height: 0.5195833333333334}
- {id: 4, label: BODY_ARM, length: 0.18503373916200072, volume: 0.16856408373117884,
  height: 0.7034126984126984}
- {id: 5, label: UNLABELED, length: 0.014763823574551558, volume: 0.009793120332966093,
  height: 0.5355555555555556}
- {id: 6, label: LEG_A, length: 0.25953373088172316, volume: 0.17554168196841718,
  height: 0.259047619047619}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
