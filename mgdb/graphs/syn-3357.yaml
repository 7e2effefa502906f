id: syn-3357
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15445379972860032, volume: 0.09588314977324933,
  height: 0.6808755760368663}
- {id: 1, label: BODY, length: 0.0912191038676134, volume: 0.23311149066493905, height: 0.5973118279569894}
- {id: 2, label: HEAD, length: 0.07944775898632911, volume: 0.1213263443076742, height: 0.8058191018342822}
- {id: 3, label: LEG_B, length: 0.2258989848130242, volume: 0.2223334707579952, height: 0.24731182795698928}
- {id: 4, label: ARM_A, length: 0.17727242770462462, volume: 0.11785146357264857,
  height: 0.8522372528616026}
- {id: 5, label: LEG_A, length: 0.22903204492122287, volume: 0.20702043701042466,
  height: 0.2249793217535153}
- {id: 6, label: UNLABELED, length: 0.016824273615523404, volume: 0.00041227398551151425,
  height: 0.9704301075268817}
- {id: 7, label: UNLABELED, length: 0.025851606363061885, volume: 0.002061369927557571,
  height: 0.9913978494623655}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
