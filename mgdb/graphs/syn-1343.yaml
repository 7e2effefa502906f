id: syn-1343
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.226149774664859, volume: 0.23692098092643052, height: 0.35327635327635326}
- {id: 1, label: LOWBODY, length: 0.07578055003507776, volume: 0.18514986376021797,
  height: 0.6394074074074073}
- {id: 2, label: ARM_B, length: 0.18988331119389207, volume: 0.08433242506811989,
  height: 0.9066666666666667}
- {id: 3, label: LEG_A, length: 0.21708356872718607, volume: 0.25326975476839236,
  height: 0.2667750677506775}
- {id: 4, label: BODY, length: 0.015784828847472097, volume: 0.017438692098092644,
  height: 0.7533333333333333}
- {id: 5, label: HEAD, length: 0.07591749228880323, volume: 0.11158038147138966, height: 0.8666666666666664}
- {id: 6, label: ARM_A, length: 0.19940047424270982, volume: 0.11130790190735695,
  height: 0.6108108108108109}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
