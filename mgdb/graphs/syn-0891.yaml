id: syn-0891
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2113542483518487, volume: 0.23927465723131355, height: 0.4034749034749035}
- {id: 1, label: BODY, length: 0.0688626104615535, volume: 0.16019460415745246, height: 0.6486486486486487}
- {id: 2, label: ARM_B, length: 0.18043835390749424, volume: 0.10685537372843874,
  height: 0.9001743679163032}
- {id: 3, label: LEG_A, length: 0.25217756614715126, volume: 0.24281291463954002,
  height: 0.2837837837837837}
- {id: 4, label: UNLABELED, length: 0.012363280782403325, volume: 0.00734188412206988,
  height: 0.7432432432432432}
- {id: 5, label: HEAD, length: 0.09215087113730841, volume: 0.13418841220698804, height: 0.8648648648648649}
- {id: 6, label: ARM_A, length: 0.18265306921224078, volume: 0.10933215391419725,
  height: 0.6503378378378378}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
