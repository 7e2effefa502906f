id: syn-4065
topology: HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2400
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2400
nodes:
- {id: 0, label: LEG_B, length: 0.28710379703837136, volume: 0.2154476592574196, height: 0.3001169590643274}
- {id: 1, label: LOWARM_B, length: 0.05300826719435111, volume: 0.08369551719855954,
  height: 0.5987301587301587}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.19637283668204972, volume: 0.37054513845771764,
  height: 0.82}
- {id: 3, label: LEG_A, length: 0.31350723711833023, volume: 0.23183906618651437,
  height: 0.26765432098765424}
- {id: 4, label: LOWARM_A, length: 0.15000786196689755, volume: 0.0984726188997889,
  height: 0.5894736842105264}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
