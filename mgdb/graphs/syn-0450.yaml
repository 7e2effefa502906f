id: syn-0450
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16433947832624224, volume: 0.10509481379940597,
  height: 0.740427927927928}
- {id: 1, label: LEG_B, length: 0.26797427533332274, volume: 0.28478409869773813,
  height: 0.29729729729729726}
- {id: 2, label: BODY, length: 0.08046696186291093, volume: 0.17637651359378567, height: 0.69009009009009}
- {id: 3, label: HEAD, length: 0.08707902352639595, volume: 0.12028786840301574, height: 0.9045045045045047}
- {id: 4, label: LEG_A, length: 0.22283068132161257, volume: 0.21270276445053687,
  height: 0.4758179231863442}
- {id: 5, label: ARM_A, length: 0.17730957962951563, volume: 0.10075394105551747,
  height: 0.7407407407407406}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
