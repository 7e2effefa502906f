id: syn-4607
topology: BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2085
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2085
nodes:
- {id: 0, label: LOWARM_B, length: 0.08864353135834002, volume: 0.06999779881135813,
  height: 0.6221810318195861}
- {id: 1, label: BODY, length: 0.024734072842555868, volume: 0.012106537530266344,
  height: 0.6094377510040161}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.2139722610053047, volume: 0.39936899258933156,
  height: 0.8190180075139266}
- {id: 3, label: LEG_A, length: 0.2230631846208815, volume: 0.1000073372954729, height: 0.14611386723364048}
- {id: 4, label: BODY_LEGS, length: 0.13060233847558592, volume: 0.23640766013647369,
  height: 0.46385542168674704}
- {id: 5, label: LEG_A, length: 0.1758345698614696, volume: 0.08357179543620222, height: 0.18042540532500367}
- {id: 6, label: LOWARM_A, length: 0.11242436687770078, volume: 0.08540611930442438,
  height: 0.6287650602409639}
- {id: 7, label: LEG_B, length: 0.030725674958161562, volume: 0.013133758896470761,
  height: 0.005622489959839357}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 7]
