id: syn-3771
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 660
nodes:
- {id: 0, label: LEG_B, length: 0.30393628934280653, volume: 0.25963488843813387,
  height: 0.25946843853820595}
- {id: 1, label: BODY_ARM, length: 0.08277743970932855, volume: 0.14122718052738337,
  height: 0.6357142857142858}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.13838140992414957, volume: 0.26140973630831643,
  height: 0.857142857142857}
- {id: 3, label: LEG_A, length: 0.32147316030464096, volume: 0.25050709939148075,
  height: 0.2532467532467532}
- {id: 4, label: ARM_A, length: 0.1534317007190743, volume: 0.08722109533468561, height: 0.6178571428571428}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
