id: syn-1332
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16631813074567361, volume: 0.07898894154818326,
  height: 0.7570512820512822}
- {id: 1, label: LEG_B, length: 0.24959041745495417, volume: 0.2370984728804634, height: 0.23846153846153845}
- {id: 2, label: BODY, length: 0.0375392660540747, volume: 0.05344918378093733, height: 0.7615384615384617}
- {id: 3, label: HEAD, length: 0.08302928378895406, volume: 0.11334913112164297, height: 0.9000000000000002}
- {id: 4, label: LOWBODY, length: 0.08624890831508655, volume: 0.18351764086361244,
  height: 0.6076923076923078}
- {id: 5, label: LEG_A, length: 0.23673558105317044, volume: 0.2351237493417588, height: 0.2504273504273504}
- {id: 6, label: ARM_A, length: 0.14053841258808653, volume: 0.09847288046340179,
  height: 0.6446886446886447}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
