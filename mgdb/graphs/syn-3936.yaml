id: syn-3936
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2850
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2850
nodes:
- {id: 0, label: BODY_LEGS, length: 0.24317990931895395, volume: 0.1725235704665116,
  height: 0.13636363636363638}
- {id: 1, label: BODY_LEGS, length: 0.24574003413041084, volume: 0.5020203257009918,
  height: 0.5816498316498316}
- {id: 2, label: BODY, length: 0.030222495551947236, volume: 0.030121219542059506,
  height: 0.8530303030303031}
- {id: 3, label: ARM_A, length: 0.21213378397669247, volume: 0.10591404432472144,
  height: 0.7205627705627705}
- {id: 4, label: ARM_B, length: 0.16982430820179145, volume: 0.07138484143504348,
  height: 0.7047272727272728}
- {id: 5, label: HEAD, length: 0.09889946882020408, volume: 0.11803599853067222, height: 0.924848484848485}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
