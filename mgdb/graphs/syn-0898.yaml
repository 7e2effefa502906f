id: syn-0898
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17843492158261967, volume: 0.09146394628999913,
  height: 0.5912280701754387}
- {id: 1, label: BODY, length: 0.010704953930725123, volume: 0.013950649577120933,
  height: 0.68859649122807}
- {id: 2, label: HEAD, length: 0.08684283002926739, volume: 0.12546865463423137, height: 0.7960526315789473}
- {id: 3, label: LOWBODY, length: 0.07959002508350592, volume: 0.18205597698142817,
  height: 0.5921052631578947}
- {id: 4, label: ARM_A, length: 0.17086375991636985, volume: 0.10384514778969395,
  height: 0.8481781376518217}
- {id: 5, label: LEG_B, length: 0.23661503880467535, volume: 0.2465777312756125, height: 0.24375000000000002}
- {id: 6, label: LEG_A, length: 0.23694847065283656, volume: 0.2366378934519138, height: 0.23876765083440307}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
