id: syn-3901
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1890
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1890
nodes:
- {id: 0, label: HEAD, length: 0.12490021541214014, volume: 0.13770844540075308, height: 0.8056818181818182}
- {id: 1, label: ARM_B, length: 0.1434793402100302, volume: 0.0864712210866057, height: 0.7875}
- {id: 2, label: UNLABELED, length: 0.030943805226374296, volume: 0.004168908015061861,
  height: 0.9687499999999999}
- {id: 3, label: ARM_A, length: 0.15695402280218837, volume: 0.10247444862829477,
  height: 0.7875000000000001}
- {id: 4, label: BODY, length: 0.08219002865980203, volume: 0.1888111888111888, height: 0.5633333333333334}
- {id: 5, label: LEG_B, length: 0.23183543694924874, volume: 0.23386229155459923,
  height: 0.23295454545454536}
- {id: 6, label: LEG_A, length: 0.22969715074021618, volume: 0.24650349650349648,
  height: 0.23181818181818173}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
