id: syn-4348
topology: ARM+BODY_ARM+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_A, length: 0.15356315946712634, volume: 0.08786986038170873,
  height: 0.6923671497584541}
- {id: 1, label: LEG_B, length: 0.27418743593713707, volume: 0.23043422569488922,
  height: 0.27376811594202893}
- {id: 2, label: BODY_ARM, length: 0.12698531623975814, volume: 0.2905085179966697,
  height: 0.6865555555555556}
- {id: 3, label: HEAD, length: 0.08258250992054662, volume: 0.13180479057256309, height: 0.9126984126984127}
- {id: 4, label: LEG_A, length: 0.2556102593063815, volume: 0.1881644677853209, height: 0.25555555555555554}
- {id: 5, label: LOWARM_A, length: 0.07717460347762829, volume: 0.07019341616498015,
  height: 0.5516666666666667}
- {id: 6, label: UNLABELED, length: 0.029896715651422025, volume: 0.0010247214038683235,
  height: 0.5066666666666667}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
