id: syn-3923
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2460
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2460
nodes:
- {id: 0, label: LOWBODY, length: 0.10705336580317906, volume: 0.2926962457337884,
  height: 0.6694194194194194}
- {id: 1, label: LEG_A, length: 0.21902689791057492, volume: 0.19044368600682593,
  height: 0.2644348894348894}
- {id: 2, label: LEG_B, length: 0.1953156138886013, volume: 0.18921501706484642, height: 0.404995904995905}
- {id: 3, label: BODY, length: 0.0243265377649258, volume: 0.036040955631399314, height: 0.8164414414414414}
- {id: 4, label: ARM_A, length: 0.1703982446060274, volume: 0.07699658703071671, height: 0.8033550792171483}
- {id: 5, label: ARM_B, length: 0.2055080919527285, volume: 0.10757679180887372, height: 0.7413542574832898}
- {id: 6, label: HEAD, length: 0.07837124807396309, volume: 0.10703071672354948, height: 0.9189189189189189}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
