id: syn-4640
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_A, length: 0.19316816047644852, volume: 0.11274903305845435,
  height: 0.6875}
- {id: 1, label: LEG_B, length: 0.1540963024191492, volume: 0.15777566956140993, height: 0.3564102564102565}
- {id: 2, label: LEG_A, length: 0.10382586854536308, volume: 0.038458731664599, height: 0.09210526315789472}
- {id: 3, label: BODY_ARM, length: 0.12083562919680228, volume: 0.2999343209516165,
  height: 0.6496031746031746}
- {id: 4, label: HEAD_UPARM, length: 0.113810949698876, volume: 0.17638473327008686,
  height: 0.8875000000000001}
- {id: 5, label: LEG_A, length: 0.04703889719186421, volume: 0.011019484784353793,
  height: 0.23750000000000002}
- {id: 6, label: LEG_B, length: 0.1136572372613529, volume: 0.14704809165876087, height: 0.3939583333333334}
- {id: 7, label: LEG_A, length: 0.15356695521014382, volume: 0.056629935050718824,
  height: 0.14218750000000002}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 6]
- [5, 6]
- [5, 7]
- [6, 7]
