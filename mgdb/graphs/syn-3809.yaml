id: syn-3809
topology: ARM+BODY+BODY_ARM+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1800
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1800
nodes:
- {id: 0, label: ARM_A, length: 0.1683746203027639, volume: 0.0892902248042435, height: 0.6887179487179487}
- {id: 1, label: BODY_ARM, length: 0.09820464915649567, volume: 0.24425359939378632,
  height: 0.6923076923076922}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.10032136843802114, volume: 0.18249557969184138,
  height: 0.8974358974358974}
- {id: 3, label: LEG_A, length: 0.2932446701845069, volume: 0.2398332912351604, height: 0.3004807692307693}
- {id: 4, label: BODY, length: 0.016078079188131825, volume: 0.01225056832533468,
  height: 0.5769230769230769}
- {id: 5, label: LOWARM_A, length: 0.05683044652809642, volume: 0.051780752715332154,
  height: 0.5470085470085468}
- {id: 6, label: LEG_B, length: 0.2669461662019842, volume: 0.1800959838343016, height: 0.28846153846153844}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
