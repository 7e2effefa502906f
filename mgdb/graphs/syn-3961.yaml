id: syn-3961
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3600
nodes:
- {id: 0, label: ARM_B, length: 0.15717855230944205, volume: 0.08845637583892617,
  height: 0.8539759036144577}
- {id: 1, label: BODY, length: 0.019254141918665067, volume: 0.03073825503355705,
  height: 0.7530120481927711}
- {id: 2, label: HEAD, length: 0.08123228932119508, volume: 0.11140939597315437, height: 0.8614457831325302}
- {id: 3, label: BODY_LEGS, length: 0.1340378282482984, volume: 0.37382550335570475,
  height: 0.5783132530120482}
- {id: 4, label: LEG_A, length: 0.21604544908447357, volume: 0.14389261744966445,
  height: 0.20006341154090043}
- {id: 5, label: ARM_A, length: 0.1754276503292796, volume: 0.10268456375838927, height: 0.8640275387263339}
- {id: 6, label: LEG_B, length: 0.2168240887886463, volume: 0.148993288590604, height: 0.1958603645350633}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
