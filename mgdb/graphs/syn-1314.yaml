id: syn-1314
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.25156776234824996, volume: 0.24889955982392958,
  height: 0.26277777777777783}
- {id: 1, label: ARM_B, length: 0.15135486499324333, volume: 0.0816326530612245, height: 0.7693589743589744}
- {id: 2, label: BODY, length: 0.07515131176483748, volume: 0.19807923169267708, height: 0.6743750000000001}
- {id: 3, label: LEG_A, length: 0.24776648684490155, volume: 0.24116313191943445,
  height: 0.2683687943262411}
- {id: 4, label: ARM_A, length: 0.19501996314153813, volume: 0.11497932506335867,
  height: 0.6976041666666667}
- {id: 5, label: HEAD, length: 0.0791396109072296, volume: 0.11524609843937576, height: 0.899375}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
