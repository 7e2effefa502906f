id: syn-4585
topology: BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: '13_39:15'
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 15
nodes:
- {id: 0, label: LEG_B, length: 0.18904446482607842, volume: 0.13381805591621224,
  height: 0.5316310098918796}
- {id: 1, label: LEG_A, length: 0.2797689622250774, volume: 0.1635073141175452, height: 0.2341137123745819}
- {id: 2, label: BODY, length: 0.02244608431678588, volume: 0.014455119882281656,
  height: 0.5249597423510467}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.23633245812279555, volume: 0.4655067947719207,
  height: 0.7752113526570048}
- {id: 4, label: LEG_A, length: 0.2724080305092628, volume: 0.22271271531204018, height: 0.24716020368194283}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
