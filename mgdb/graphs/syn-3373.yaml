id: syn-3373
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 1
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.02607284788300756, volume: 0.0016194817658349329,
  height: 0.5777777777777778}
- {id: 1, label: UNLABELED, length: 0.03700219492202844, volume: 0.0025191938579654507,
  height: 0.5617283950617284}
- {id: 2, label: ARM_A, length: 0.18513427537474278, volume: 0.10892514395393474,
  height: 0.74419222089473}
- {id: 3, label: LOWARM_A, length: 0.08433249886375524, volume: 0.17490403071017274,
  height: 0.6733539094650206}
- {id: 4, label: LEG_B, length: 0.28491887343143946, volume: 0.24826055662188098,
  height: 0.2732994432340837}
- {id: 5, label: HEAD_UPARM, length: 0.10961415232333496, volume: 0.21359165067178504,
  height: 0.8886722980290233}
- {id: 6, label: LEG_A, length: 0.27292515720169164, volume: 0.2501799424184261, height: 0.3176206509539843}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
