id: syn-2578
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17186971973098858, volume: 0.10480442176870748,
  height: 0.8310185185185185}
- {id: 1, label: LEG_B, length: 0.23333841718686774, volume: 0.23958333333333334,
  height: 0.245}
- {id: 2, label: BODY, length: 0.014049355286450956, volume: 0.01594387755102041,
  height: 0.6522222222222223}
- {id: 3, label: HEAD, length: 0.06926901130479331, volume: 0.10469812925170069, height: 0.7397777777777779}
- {id: 4, label: LOWBODY, length: 0.07980227400492952, volume: 0.19313350340136054,
  height: 0.56}
- {id: 5, label: LEG_A, length: 0.24392586791547127, volume: 0.24309098639455784,
  height: 0.23576923076923076}
- {id: 6, label: ARM_A, length: 0.15915309341506317, volume: 0.09725765306122448,
  height: 0.6164516129032258}
- {id: 7, label: UNLABELED, length: 0.028592261155435575, volume: 0.001488095238095238,
  height: 0.49}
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
- [6, 7]
