id: syn-4014
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 870
nodes:
- {id: 0, label: LEG_B, length: 0.21251529212869372, volume: 0.16418092909535453,
  height: 0.309052059052059}
- {id: 1, label: BODY_LEGS, length: 0.13990390078489207, volume: 0.36332518337408315,
  height: 0.7931235431235432}
- {id: 2, label: LEG_A, length: 0.21599535351554977, volume: 0.15574572127139363,
  height: 0.29939668174962286}
- {id: 3, label: ARM_B, length: 0.15426208627506305, volume: 0.10012224938875305,
  height: 0.7499999999999999}
- {id: 4, label: BODY, length: 0.021537278235256415, volume: 0.019070904645476772,
  height: 0.9038461538461537}
- {id: 5, label: ARM_A, length: 0.16677081515382192, volume: 0.07921760391198045,
  height: 0.7415384615384614}
- {id: 6, label: HEAD, length: 0.08901527390672297, volume: 0.11833740831295843, height: 0.9461538461538461}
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
