id: syn-4616
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1005
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1005
nodes:
- {id: 0, label: BODY_LEGS, length: 0.38828996498700674, volume: 0.6494807929707357,
  height: 0.5002054442732409}
- {id: 1, label: ARM_B, length: 0.23163290311567822, volume: 0.10972333163895141,
  height: 0.761919191919192}
- {id: 2, label: ARM_A, length: 0.23951882748548492, volume: 0.11008641347759784,
  height: 0.7706773618538326}
- {id: 3, label: HEAD, length: 0.1081984837707612, volume: 0.13012853097088084, height: 0.9670231729055258}
- {id: 4, label: UNLABELED, length: 0.03235982064106885, volume: 0.0005809309418342895,
  height: 0.5127272727272728}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
