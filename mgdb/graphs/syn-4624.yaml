id: syn-4624
topology: ARM+BODY+HEAD_UPARMS_BODY+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 285
nodes:
- {id: 0, label: HEAD_UPARMS_BODY, length: 0.09929808693303217, volume: 0.21059841384282624,
  height: 0.8940443213296396}
- {id: 1, label: LOWARM_A, length: 0.08506649995386904, volume: 0.10425378514780101,
  height: 0.5705971659919028}
- {id: 2, label: BODY, length: 0.07989196784300275, volume: 0.1426820475847152, height: 0.6896146616541352}
- {id: 3, label: ARM_A, length: 0.16781113217069032, volume: 0.09834174477289113,
  height: 0.8138401559454191}
- {id: 4, label: LEG_A, length: 0.25119149032333654, volume: 0.20706560922855083,
  height: 0.3259788189987163}
- {id: 5, label: LEG_B, length: 0.26493292315795364, volume: 0.23388608507570294,
  height: 0.2836813501144165}
- {id: 6, label: UNLABELED, length: 0.051807899618115556, volume: 0.003172314347512617,
  height: 0.8991228070175439}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
