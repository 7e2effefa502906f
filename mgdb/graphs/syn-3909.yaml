id: syn-3909
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2040
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2040
nodes:
- {id: 0, label: ARM_B, length: 0.19996186853136694, volume: 0.10524923971968797,
  height: 0.8326947637292464}
- {id: 1, label: BODY_LEGS, length: 0.18150677118866984, volume: 0.494777204812905,
  height: 0.4885057471264368}
- {id: 2, label: BODY, length: 0.013921550737244335, volume: 0.012561152981621053,
  height: 0.7011494252873564}
- {id: 3, label: LEG_B, length: 0.1541988736921123, volume: 0.09096919211952931, height: 0.12921125644074513}
- {id: 4, label: LEG_A, length: 0.16251001890103683, volume: 0.0893825201639561, height: 0.12881490289338088}
- {id: 5, label: HEAD, length: 0.0967886230885608, volume: 0.1234959672087796, height: 0.810344827586207}
- {id: 6, label: ARM_A, length: 0.1911122938610088, volume: 0.08356472299352109, height: 0.8377281947261664}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
