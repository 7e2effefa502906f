id: syn-4671
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_B, length: 0.14197490263655835, volume: 0.11654054054054054,
  height: 0.6721967963386728}
- {id: 1, label: HEAD_UPARM, length: 0.10268434140724234, volume: 0.17563963963963963,
  height: 0.894736842105263}
- {id: 2, label: UNLABELED, length: 0.01324731754282469, volume: 0.0025225225225225223,
  height: 0.7763157894736842}
- {id: 3, label: BODY, length: 0.10268434140724236, volume: 0.17066666666666666, height: 0.6578947368421053}
- {id: 4, label: LEG_B, length: 0.28338329226897974, volume: 0.2077117117117117, height: 0.2480811403508772}
- {id: 5, label: ARM_A, length: 0.1221039263223213, volume: 0.11286486486486487, height: 0.7085526315789474}
- {id: 6, label: LEG_A, length: 0.23392187841483128, volume: 0.21405405405405406,
  height: 0.3080296896086369}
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
