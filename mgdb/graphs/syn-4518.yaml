id: syn-4518
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1455
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1455
nodes:
- {id: 0, label: UNLABELED, length: 0.028461317332702053, volume: 0.0026199443261830683,
  height: 0.9696969696969697}
- {id: 1, label: ARM_B, length: 0.13529371181058855, volume: 0.06598984771573604,
  height: 0.8151075977162928}
- {id: 2, label: UNLABELED, length: 0.02648815040806825, volume: 0.0011462256427050923,
  height: 0.9696969696969697}
- {id: 3, label: HEAD, length: 0.060717091783294964, volume: 0.10487964630751596,
  height: 0.826262626262626}
- {id: 4, label: BODY, length: 0.03665555687607388, volume: 0.05198952022269527, height: 0.7205387205387206}
- {id: 5, label: LEG_B, length: 0.195705020093443, volume: 0.1422138529556247, height: 0.22774621212121213}
- {id: 6, label: BODY_LEGS, length: 0.1302172414325416, volume: 0.3421483543474701,
  height: 0.5210803689064558}
- {id: 7, label: LEG_A, length: 0.1990716904821761, volume: 0.17594563615523168, height: 0.24646464646464644}
- {id: 8, label: ARM_A, length: 0.1873902197811115, volume: 0.11306697232683806, height: 0.6551724137931033}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
