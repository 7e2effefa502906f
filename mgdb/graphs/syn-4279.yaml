id: syn-4279
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 510
nodes:
- {id: 0, label: LEG_B, length: 0.026214787788423604, volume: 0.010451185317359163,
  height: 0.04155844155844156}
- {id: 1, label: LEG_A, length: 0.24065101139382622, volume: 0.137139943920469, height: 0.18514044095439444}
- {id: 2, label: LEG_A, length: 0.18843716736474347, volume: 0.1273260260005098, height: 0.25932132383745277}
- {id: 3, label: ARM_B, length: 0.1166952885716118, volume: 0.10553148100943155, height: 0.7812713602187286}
- {id: 4, label: BODY_LEGS, length: 0.15867128564134605, volume: 0.3968901351006882,
  height: 0.6168831168831168}
- {id: 5, label: BODY, length: 0.020271490236231666, volume: 0.013764975783838897,
  height: 0.8127705627705628}
- {id: 6, label: HEAD, length: 0.08008674872462548, volume: 0.11496303849095078, height: 0.9214119214119212}
- {id: 7, label: ARM_A, length: 0.1689722202791917, volume: 0.09393321437675248, height: 0.7101170434503767}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
