id: syn-4682
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_B, length: 0.13174793668232263, volume: 0.11299940369707809,
  height: 0.7708333333333335}
- {id: 1, label: BODY, length: 0.03723513924636783, volume: 0.035181872391174714,
  height: 0.8069444444444444}
- {id: 2, label: LOWBODY, length: 0.13254903850616495, volume: 0.26975253428741797,
  height: 0.6437499999999999}
- {id: 3, label: LEG_B, length: 0.23206623040566499, volume: 0.1800834824090638, height: 0.26875}
- {id: 4, label: LEG_A, length: 0.2514258170768081, volume: 0.1774746571258199, height: 0.2502906976744186}
- {id: 5, label: HEAD_UPARM, length: 0.0817438673044305, volume: 0.14803220035778172,
  height: 0.9243589743589744}
- {id: 6, label: ARM_A, length: 0.13323197077824092, volume: 0.07647584973166367,
  height: 0.7263888888888886}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
