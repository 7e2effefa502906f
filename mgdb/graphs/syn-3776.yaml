id: syn-3776
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 780
nodes:
- {id: 0, label: LEG_B, length: 0.22394839839892314, volume: 0.14044213263979194,
  height: 0.21807081807081807}
- {id: 1, label: ARM_B, length: 0.13928152611059008, volume: 0.11404421326397919,
  height: 0.7375679875679875}
- {id: 2, label: BODY_LEGS, length: 0.1677028889015431, volume: 0.3802340702210663,
  height: 0.6153846153846153}
- {id: 3, label: LEG_A, length: 0.23279388053099842, volume: 0.14928478543563067,
  height: 0.21236942070275402}
- {id: 4, label: BODY, length: 0.01755481646569141, volume: 0.025357607282184655,
  height: 0.8062678062678063}
- {id: 5, label: HEAD, length: 0.0913212262262925, volume: 0.11300390117035111, height: 0.9102564102564101}
- {id: 6, label: ARM_A, length: 0.1273972633659614, volume: 0.07763328998699609, height: 0.7499999999999998}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
