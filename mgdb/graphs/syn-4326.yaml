id: syn-4326
topology: ARM*2+BODY+BODY_UPARM+HEAD_UPARMS_BODY+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 810
nodes:
- {id: 0, label: UNLABELED, length: 0.026218338204384514, volume: 0.001039906408423242,
  height: 0.5289351851851851}
- {id: 1, label: BODY, length: 0.03511207316799902, volume: 0.08514233718965293, height: 0.5958994708994708}
- {id: 2, label: LEG_B, length: 0.2490438917337051, volume: 0.21188093071623557, height: 0.2530146425495262}
- {id: 3, label: ARM_B, length: 0.12970477568922134, volume: 0.08280254777070063,
  height: 0.6549707602339181}
- {id: 4, label: BODY_UPARM, length: 0.06724271154827272, volume: 0.1163395294423502,
  height: 0.7087542087542089}
- {id: 5, label: LEG_A, length: 0.25686689130322016, volume: 0.220850123488886, height: 0.25333763996554687}
- {id: 6, label: ARM_A, length: 0.13908830405554276, volume: 0.09645131938125569,
  height: 0.677910052910053}
- {id: 7, label: HEAD_UPARMS_BODY, length: 0.09672301429765442, volume: 0.1854933056024958,
  height: 0.8952546296296297}
edges:
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 7]
- [6, 7]
