id: syn-0460
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17187874667637917, volume: 0.08644400785854617,
  height: 0.6407027363184079}
- {id: 1, label: LOWBODY, length: 0.06477130809042561, volume: 0.02848722986247544,
  height: 0.7566711895070105}
- {id: 2, label: HEAD, length: 0.06354610385702407, volume: 0.10576293385723641, height: 0.9025704809286899}
- {id: 3, label: LEG_B, length: 0.21111192312340948, volume: 0.22636978825583934,
  height: 0.3778251599147123}
- {id: 4, label: LOWBODY, length: 0.06567903806821838, volume: 0.15902641344684565,
  height: 0.6724071947952546}
- {id: 5, label: BODY, length: 0.014961797655003953, volume: 0.015717092337917484,
  height: 0.792703150912106}
- {id: 6, label: ARM_A, length: 0.16405900117704894, volume: 0.10139707487448155,
  height: 0.9485903814262026}
- {id: 7, label: LEG_A, length: 0.24399208135249026, volume: 0.27679545950665796,
  height: 0.26834577114427866}
edges:
- [0, 1]
- [0, 4]
- [0, 5]
- [1, 4]
- [1, 5]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
