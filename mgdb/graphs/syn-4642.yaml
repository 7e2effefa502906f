id: syn-4642
topology: BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1185
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1185
nodes:
- {id: 0, label: BODY_ARM, length: 0.0908491321818099, volume: 0.14796602592758157,
  height: 0.6274796106287819}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.31113908072469854, volume: 0.38272984652063774,
  height: 0.8716849224530132}
- {id: 2, label: LEG_B, length: 0.3187908032710721, volume: 0.22790940247355088, height: 0.2857142857142857}
- {id: 3, label: LEG_A, length: 0.27922098382241956, volume: 0.24139472507822976,
  height: 0.49242424242424243}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [2, 3]
