id: syn-3826
topology: ARM+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2280
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2280
nodes:
- {id: 0, label: LEG_B, length: 0.24109035314769514, volume: 0.12604722010662606,
  height: 0.18235294117647058}
- {id: 1, label: BODY_LEGS, length: 0.20083808960009536, volume: 0.43386646356943387,
  height: 0.58}
- {id: 2, label: LEG_A, length: 0.2620786852289702, volume: 0.12287382584412286, height: 0.17222222222222217}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.13614439567505265, volume: 0.2277227722772277,
  height: 0.88}
- {id: 4, label: ARM_A, length: 0.15984847634818658, volume: 0.08948971820258948,
  height: 0.6890909090909091}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
