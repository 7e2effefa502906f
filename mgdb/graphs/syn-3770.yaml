id: syn-3770
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 600
nodes:
- {id: 0, label: LOWARM_A, length: 0.08636462068851504, volume: 0.062768375852488,
  height: 0.5958672086720866}
- {id: 1, label: LEG_B, length: 0.25200660701400224, volume: 0.12541045718615812,
  height: 0.2135275519421861}
- {id: 2, label: BODY_ARM, length: 0.11317055303888983, volume: 0.2126799696893155,
  height: 0.7068388330942134}
- {id: 3, label: HEAD_UPARM, length: 0.09999276137816562, volume: 0.16279363475625158,
  height: 0.9024390243902439}
- {id: 4, label: BODY_LEGS, length: 0.09181882206670873, volume: 0.19727203839353372,
  height: 0.5180023228803717}
- {id: 5, label: LEG_A, length: 0.21562388807726632, volume: 0.13412477898459207,
  height: 0.24403356936795176}
- {id: 6, label: ARM_A, length: 0.14102274773645232, volume: 0.10495074513766102,
  height: 0.7329268292682927}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
