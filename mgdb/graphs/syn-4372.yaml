id: syn-4372
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 780
nodes:
- {id: 0, label: ARM_A, length: 0.1652236234711951, volume: 0.08987895956734485, height: 0.8312236286919831}
- {id: 1, label: HEAD, length: 0.08251682148454247, volume: 0.1091939222250837, height: 0.8979895755770663}
- {id: 2, label: LEG_A, length: 0.20761551959042412, volume: 0.15838269379345868,
  height: 0.19947257383966246}
- {id: 3, label: LEG_B, length: 0.21669832931741265, volume: 0.1510430079835179, height: 0.2058855349994591}
- {id: 4, label: BODY_LEGS, length: 0.12997360062384822, volume: 0.3812773628637651,
  height: 0.614086335605323}
- {id: 5, label: ARM_B, length: 0.19797210551257746, volume: 0.11022405356682977,
  height: 0.8549435511460826}
edges:
- [0, 1]
- [0, 4]
- [0, 5]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
