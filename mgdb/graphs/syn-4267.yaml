id: syn-4267
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 420
nodes:
- {id: 0, label: ARM_B, length: 0.15235863482650408, volume: 0.112109375, height: 0.6650883838383838}
- {id: 1, label: LEG_B, length: 0.2593903969889745, volume: 0.2451822916666667, height: 0.2726449275362318}
- {id: 2, label: HEAD, length: 0.09204758771226906, volume: 0.14700520833333333, height: 0.8953993055555554}
- {id: 3, label: BODY, length: 0.07931865211643631, volume: 0.15208333333333335, height: 0.6810185185185186}
- {id: 4, label: LEG_A, length: 0.2537937030827133, volume: 0.24778645833333335, height: 0.308531746031746}
- {id: 5, label: ARM_A, length: 0.16309102527310282, volume: 0.09583333333333334,
  height: 0.7291666666666665}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
