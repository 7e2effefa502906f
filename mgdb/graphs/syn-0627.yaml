id: syn-0627
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1884142580598492, volume: 0.10103048974822054, height: 0.8394383394383396}
- {id: 1, label: LEG_B, length: 0.23783732813951544, volume: 0.2586847976203124, height: 0.27050264550264547}
- {id: 2, label: BODY, length: 0.06996778552173501, volume: 0.18145118453203019, height: 0.6792717086834735}
- {id: 3, label: HEAD, length: 0.07752904207953563, volume: 0.11165409539997874, height: 0.8981481481481483}
- {id: 4, label: LEG_A, length: 0.2378373281395155, volume: 0.24784871985551898, height: 0.27050264550264547}
- {id: 5, label: ARM_A, length: 0.18841425805984924, volume: 0.09933071284393924,
  height: 0.8394383394383396}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
