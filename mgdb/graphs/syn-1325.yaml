id: syn-1325
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18924466735626488, volume: 0.11178286596346798,
  height: 0.8446294094332145}
- {id: 1, label: HEAD, length: 0.08186775389743937, volume: 0.1254180602006689, height: 0.7988505747126436}
- {id: 2, label: BODY, length: 0.028285890413014124, volume: 0.02276820169796758,
  height: 0.6942528735632184}
- {id: 3, label: LOWBODY, length: 0.06257461326319473, volume: 0.11191149987136609,
  height: 0.5632183908045976}
- {id: 4, label: LEG_B, length: 0.276862973881024, volume: 0.2410599434010805, height: 0.2526389866291344}
- {id: 5, label: LOWBODY, length: 0.034524907094115875, volume: 0.04888088500128634,
  height: 0.6494252873563218}
- {id: 6, label: LEG_A, length: 0.24453525595357228, volume: 0.22613841008489838,
  height: 0.26436781609195403}
- {id: 7, label: LOWARM_A, length: 0.04827148821315358, volume: 0.05634165165937741,
  height: 0.6117496807151979}
- {id: 8, label: ARM_A, length: 0.03383244992822119, volume: 0.0556984821198868, height: 0.6863711001642037}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 8]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 6]
- [5, 7]
- [5, 8]
