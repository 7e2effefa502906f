id: syn-4424
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2340
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2340
nodes:
- {id: 0, label: BODY_LEGS, length: 0.14227654444007212, volume: 0.36617004880554843,
  height: 0.638157894736842}
- {id: 1, label: LEG_A, length: 0.22609767719005144, volume: 0.1645260724377087, height: 0.20864661654135336}
- {id: 2, label: LEG_B, length: 0.19911798720746246, volume: 0.16311328024659644,
  height: 0.23684210526315785}
- {id: 3, label: ARM_A, length: 0.16970331099279376, volume: 0.10827125610069353,
  height: 0.8747731397459163}
- {id: 4, label: BODY, length: 0.026771385462235446, volume: 0.04135628050346776,
  height: 0.8289473684210527}
- {id: 5, label: HEAD, length: 0.061848985754388804, volume: 0.09170305676855894,
  height: 0.9276315789473684}
- {id: 6, label: ARM_B, length: 0.17418410895299596, volume: 0.06486000513742615,
  height: 0.8245614035087719}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
