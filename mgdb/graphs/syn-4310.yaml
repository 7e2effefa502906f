id: syn-4310
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 60
nodes:
- {id: 0, label: UNLABELED, length: 0.03600989089129322, volume: 0.0005011903270266884,
  height: 0.5706018518518517}
- {id: 1, label: ARM_A, length: 0.1971227159848959, volume: 0.09359729357223405, height: 0.7324459876543211}
- {id: 2, label: HEAD, length: 0.09951512801316588, volume: 0.11539907279789499, height: 0.9166666666666667}
- {id: 3, label: UNLABELED, length: 0.01924735123906523, volume: 0.009773211377020422,
  height: 0.8194444444444444}
- {id: 4, label: BODY_LEGS, length: 0.47443953417945334, volume: 0.6828718205738629,
  height: 0.4027777777777778}
- {id: 5, label: ARM_B, length: 0.17366537969212645, volume: 0.0978574113519609, height: 0.7556818181818183}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
