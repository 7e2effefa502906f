id: syn-4561
topology: ARM+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 375
nodes:
- {id: 0, label: BODY_LEGS, length: 0.3587945211712237, volume: 0.1359879121855835,
  height: 0.13217592592592595}
- {id: 1, label: BODY_LEGS, length: 0.3071674133979647, volume: 0.5612834414718691,
  height: 0.5414292497625831}
- {id: 2, label: ARM_A, length: 0.20960616672032514, volume: 0.0965247533552573, height: 0.7430555555555556}
- {id: 3, label: HEAD_UPARM, length: 0.12443189871048649, volume: 0.20620389298729003,
  height: 0.9027777777777778}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
