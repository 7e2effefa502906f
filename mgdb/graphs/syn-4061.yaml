id: syn-4061
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2280
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2280
nodes:
- {id: 0, label: LEG_B, length: 0.24357719149952506, volume: 0.24177474402730376,
  height: 0.24699999999999991}
- {id: 1, label: BODY, length: 0.0831486701710968, volume: 0.19071672354948807, height: 0.5876923076923077}
- {id: 2, label: ARM_B, length: 0.17537234247455558, volume: 0.09952218430034131,
  height: 0.8223809523809523}
- {id: 3, label: LEG_A, length: 0.24524059163806505, volume: 0.24245733788395904,
  height: 0.2753488372093023}
- {id: 4, label: HEAD, length: 0.08792694844016946, volume: 0.1392491467576792, height: 0.7925}
- {id: 5, label: ARM_A, length: 0.16473425577658796, volume: 0.08627986348122867,
  height: 0.8385185185185186}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
