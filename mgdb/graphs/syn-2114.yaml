id: syn-2114
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.031557900498052086, volume: 0.0019123271550456017,
  height: 0.5511111111111111}
- {id: 1, label: ARM_B, length: 0.14021227082148982, volume: 0.07355104442483083,
  height: 0.6851851851851852}
- {id: 2, label: HEAD, length: 0.06978871404364007, volume: 0.1145189761694616, height: 0.9126984126984126}
- {id: 3, label: BODY, length: 0.019422992841776728, volume: 0.018020005884083555,
  height: 0.7944444444444444}
- {id: 4, label: LOWBODY, length: 0.07120483779509555, volume: 0.18623124448367168,
  height: 0.6733333333333333}
- {id: 5, label: ARM_A, length: 0.17637721626905542, volume: 0.127831715210356, height: 0.7715555555555556}
- {id: 6, label: LEG_B, length: 0.23877951662990943, volume: 0.24367461017946454,
  height: 0.2744927536231883}
- {id: 7, label: LEG_A, length: 0.2526565511009808, volume: 0.2342600764930862, height: 0.2714893617021278}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
