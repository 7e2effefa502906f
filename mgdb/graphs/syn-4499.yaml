id: syn-4499
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2535
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2535
nodes:
- {id: 0, label: BODY_LEGS, length: 0.3963512305449182, volume: 0.25542210317117425,
  height: 0.21712158808933}
- {id: 1, label: BODY_LEGS, length: 0.1323058095620122, volume: 0.3598029897174458,
  height: 0.6004884004884005}
- {id: 2, label: BODY, length: 0.0353632530955125, volume: 0.0504622828998531, height: 0.8}
- {id: 3, label: ARM_B, length: 0.16577416378355916, volume: 0.12468677093234251,
  height: 0.7222222222222223}
- {id: 4, label: ARM_A, length: 0.1844038553724459, volume: 0.0836429620668798, height: 0.7598585322723255}
- {id: 5, label: HEAD, length: 0.08580168764155206, volume: 0.1259828912123045, height: 0.9170940170940172}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
