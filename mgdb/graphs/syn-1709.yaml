id: syn-1709
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15514060045976336, volume: 0.09870028339685331,
  height: 0.8101851851851851}
- {id: 1, label: LOWBODY, length: 0.07743390328883562, volume: 0.18420795465650347,
  height: 0.6881613756613757}
- {id: 2, label: LEG_B, length: 0.23692359056860826, volume: 0.23512166520082087,
  height: 0.32249322493224936}
- {id: 3, label: BODY, length: 0.01390116737543722, volume: 0.012801719925730478,
  height: 0.8040123456790124}
- {id: 4, label: HEAD, length: 0.07776614087086342, volume: 0.11883123228769667, height: 0.915740740740741}
- {id: 5, label: LEG_A, length: 0.2529336985046098, volume: 0.24450307827616533, height: 0.2808956916099773}
- {id: 6, label: ARM_A, length: 0.18590089893188236, volume: 0.10583406625622983,
  height: 0.7619474313022702}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 6]
