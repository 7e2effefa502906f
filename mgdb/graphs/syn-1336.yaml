id: syn-1336
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1704440838035566, volume: 0.10426670325147483, height: 0.7016129032258063}
- {id: 1, label: HEAD, length: 0.07790330191677201, volume: 0.11071477568939497, height: 0.904954954954955}
- {id: 2, label: BODY, length: 0.05172230017905446, volume: 0.11867197146384963, height: 0.7303439803439803}
- {id: 3, label: ARM_A, length: 0.1904608383081282, volume: 0.09260529565098094, height: 0.8658585055643879}
- {id: 4, label: LOWBODY, length: 0.03601812967695841, volume: 0.032377555220194816,
  height: 0.6452702702702703}
- {id: 5, label: LOWBODY, length: 0.025973435074121042, volume: 0.043352997667718475,
  height: 0.6283783783783784}
- {id: 6, label: LEG_B, length: 0.24677744032315446, volume: 0.2569625463026478, height: 0.28522139160437027}
- {id: 7, label: LEG_A, length: 0.20070047071825478, volume: 0.2410481547537385, height: 0.4716216216216216}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
