id: syn-0026
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23042876747298155, volume: 0.2465378421900161, height: 0.2964113181504485}
- {id: 1, label: ARM_B, length: 0.17823060108370162, volume: 0.11272141706924316,
  height: 0.850090579710145}
- {id: 2, label: BODY, length: 0.08130612794560353, volume: 0.19468599033816425, height: 0.6821256038647344}
- {id: 3, label: LEG_A, length: 0.246047112665476, volume: 0.23349436392914655, height: 0.27042160737812904}
- {id: 4, label: HEAD, length: 0.07413109995803158, volume: 0.11948470209339775, height: 0.9047619047619051}
- {id: 5, label: ARM_A, length: 0.18985629087420575, volume: 0.0930756843800322, height: 0.8776641091219095}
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
