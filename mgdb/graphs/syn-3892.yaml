id: syn-3892
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1620
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1620
nodes:
- {id: 0, label: ARM_A, length: 0.18305840981829324, volume: 0.09521938441388342,
  height: 0.6365811965811966}
- {id: 1, label: LEG_B, length: 0.2802127194367553, volume: 0.241388343156516, height: 0.26231884057971006}
- {id: 2, label: BODY_ARM, length: 0.11198985631915498, volume: 0.24099541584806808,
  height: 0.6669281045751633}
- {id: 3, label: HEAD_UPARM, length: 0.11496249692081455, volume: 0.16843483955468236,
  height: 0.8928104575163398}
- {id: 4, label: LEG_A, length: 0.309776517504982, volume: 0.25396201702685, height: 0.2660869565217391}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
