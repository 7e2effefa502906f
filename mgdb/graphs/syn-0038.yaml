id: syn-0038
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15715213020845736, volume: 0.08124999999999999,
  height: 0.8082264957264957}
- {id: 1, label: BODY, length: 0.013093106648074662, volume: 0.017788461538461538,
  height: 0.7916666666666666}
- {id: 2, label: HEAD, length: 0.08647845401507342, volume: 0.11987179487179485, height: 0.9027777777777778}
- {id: 3, label: LEG_B, length: 0.24169740514641594, volume: 0.21185897435897436,
  height: 0.2847222222222222}
- {id: 4, label: LOWBODY, length: 0.09449631162397978, volume: 0.22596153846153844,
  height: 0.6736111111111112}
- {id: 5, label: ARM_A, length: 0.16877393257166298, volume: 0.09054487179487178,
  height: 0.7812500000000002}
- {id: 6, label: LEG_A, length: 0.23830865978633575, volume: 0.25272435897435896,
  height: 0.2880291005291006}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
