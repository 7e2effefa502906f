id: syn-3835
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2550
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2550
nodes:
- {id: 0, label: ARM_B, length: 0.15064322067269512, volume: 0.09003462870334744,
  height: 0.6862026862026861}
- {id: 1, label: LEG_B, length: 0.1811725769415045, volume: 0.08823906630755418, height: 0.14382552313586797}
- {id: 2, label: BODY, length: 0.023914800205350414, volume: 0.018725150698986788,
  height: 0.7884615384615384}
- {id: 3, label: HEAD, length: 0.10538004979476193, volume: 0.1582659997434911, height: 0.9038461538461537}
- {id: 4, label: BODY_LEGS, length: 0.22575065503331349, volume: 0.4651789149672951,
  height: 0.5510378510378509}
- {id: 5, label: LEG_A, length: 0.18832077221058788, volume: 0.08580223162754905,
  height: 0.13454645712710228}
- {id: 6, label: ARM_A, length: 0.1248179251417867, volume: 0.09375400795177631, height: 0.7239819004524887}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
