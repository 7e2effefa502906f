id: syn-1735
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16771432157124644, volume: 0.09364731653888281,
  height: 0.7865828092243187}
- {id: 1, label: LEG_B, length: 0.19426027576947086, volume: 0.2613179992698065, height: 0.3476589797344514}
- {id: 2, label: LOWBODY, length: 0.048541382920435465, volume: 0.05403431909456005,
  height: 0.6955974842767295}
- {id: 3, label: LOWBODY, length: 0.04353429295105482, volume: 0.07082876962395034,
  height: 0.6509433962264151}
- {id: 4, label: LOWBODY, length: 0.018079396410529792, volume: 0.0198977729098211,
  height: 0.7625786163522011}
- {id: 5, label: HEAD, length: 0.14808770848095823, volume: 0.14603870025556773, height: 0.8909853249475892}
- {id: 6, label: LEG_A, length: 0.2174220053169069, volume: 0.27683461117196057, height: 0.2897798742138365}
- {id: 7, label: BODY, length: 0.014467056077606299, volume: 0.010040160642570281,
  height: 0.8113207547169811}
- {id: 8, label: ARM_A, length: 0.14789356050179114, volume: 0.06736035049288061,
  height: 0.9013062409288823}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
- [5, 8]
- [7, 8]
