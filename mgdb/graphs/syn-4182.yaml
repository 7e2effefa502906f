id: syn-4182
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 120
nodes:
- {id: 0, label: LEG_A, length: 0.19985883635399931, volume: 0.13746499452088157,
  height: 0.19412915851272022}
- {id: 1, label: BODY_LEGS, length: 0.14688718322529912, volume: 0.4098380616096433,
  height: 0.6095890410958903}
- {id: 2, label: LEG_B, length: 0.20055063187303096, volume: 0.14379642030926582,
  height: 0.23630136986301373}
- {id: 3, label: ARM_B, length: 0.17415903537853483, volume: 0.08766589553147451,
  height: 0.756299678674108}
- {id: 4, label: BODY, length: 0.014543038344153022, volume: 0.019603068306343608,
  height: 0.8112633181126332}
- {id: 5, label: ARM_A, length: 0.18850040185322461, volume: 0.09874589066114697,
  height: 0.7187214611872147}
- {id: 6, label: HEAD, length: 0.07550087297175813, volume: 0.10288566906124438, height: 0.9174569722514926}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
