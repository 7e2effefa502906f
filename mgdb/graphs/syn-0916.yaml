id: syn-0916
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 1
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.04441043141257211, volume: 0.0031345232912494557,
  height: 0.562709590878605}
- {id: 1, label: UNLABELED, length: 0.02799968572265205, volume: 0.0012189812799303437,
  height: 0.5652582159624412}
- {id: 2, label: ARM_A, length: 0.17241586869093936, volume: 0.09412276882890727,
  height: 0.7496713615023475}
- {id: 3, label: BODY_ARM, length: 0.10070073638371223, volume: 0.25380931649978233,
  height: 0.6901408450704225}
- {id: 4, label: HEAD_UPARM, length: 0.10408671708215565, volume: 0.15829342620809753,
  height: 0.9075704225352113}
- {id: 5, label: LEG_B, length: 0.28437201201524054, volume: 0.24640835872877667,
  height: 0.2756081946222791}
- {id: 6, label: LEG_A, length: 0.26601454869272806, volume: 0.24301262516325642,
  height: 0.3372668443090978}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
