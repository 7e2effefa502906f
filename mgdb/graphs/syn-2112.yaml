id: syn-2112
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1442646454514115, volume: 0.08721514098107379, height: 0.7990599294947122}
- {id: 1, label: LEG_B, length: 0.23812916935686707, volume: 0.24024719969100042,
  height: 0.3265188265188264}
- {id: 2, label: BODY, length: 0.026539597778435488, volume: 0.03514870606411742,
  height: 0.7828828828828828}
- {id: 3, label: HEAD, length: 0.0891082285043739, volume: 0.12112784859018928, height: 0.9054054054054054}
- {id: 4, label: LOWBODY, length: 0.07105445930750443, volume: 0.15372730784086525,
  height: 0.668918918918919}
- {id: 5, label: LEG_A, length: 0.24088156624415263, volume: 0.2450366937041329, height: 0.27859381120250676}
- {id: 6, label: ARM_A, length: 0.19002233335725494, volume: 0.1174971031286211, height: 0.7635861668119731}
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
