id: syn-3970
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3870
nodes:
- {id: 0, label: BODY_LEGS, length: 0.19031331082978514, volume: 0.46319336443753245,
  height: 0.4887244538407328}
- {id: 1, label: BODY_LEGS, length: 0.31933700047548746, volume: 0.2099533437013997,
  height: 0.14174017642341616}
- {id: 2, label: ARM_B, length: 0.21250623847345795, volume: 0.10134784862623122,
  height: 0.8223514211886305}
- {id: 3, label: ARM_A, length: 0.1871224594613069, volume: 0.11016070502851219, height: 0.8063226744186047}
- {id: 4, label: HEAD, length: 0.09072099075996246, volume: 0.11534473820632453, height: 0.784156976744186}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [2, 3]
- [2, 4]
- [3, 4]
