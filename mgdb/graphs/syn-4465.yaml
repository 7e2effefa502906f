id: syn-4465
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.17104070495000237, volume: 0.10705925834667981,
  height: 0.6628571428571429}
- {id: 1, label: HEAD, length: 0.11711719022973822, volume: 0.12886534433904154, height: 0.884873949579832}
- {id: 2, label: LEG_B, length: 0.1726192205754975, volume: 0.1110016015769373, height: 0.16428571428571428}
- {id: 3, label: BODY_LEGS, length: 0.21613374996715554, volume: 0.4479487495380067,
  height: 0.5361904761904761}
- {id: 4, label: ARM_A, length: 0.1565949358294885, volume: 0.09818898607860048, height: 0.646753246753247}
- {id: 5, label: LEG_A, length: 0.16649419844811797, volume: 0.10693606012073427,
  height: 0.17142857142857143}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
