id: syn-3984
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4290
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4290
nodes:
- {id: 0, label: BODY_LEGS, length: 0.1571076236965383, volume: 0.382108626198083,
  height: 0.6217948717948718}
- {id: 1, label: LEG_A, length: 0.22378629442075287, volume: 0.14440894568690094,
  height: 0.20186684660368873}
- {id: 2, label: ARM_A, length: 0.17424957014264808, volume: 0.11424920127795526,
  height: 0.7092434314656538}
- {id: 3, label: LEG_B, length: 0.19622573529508652, volume: 0.1414696485623003, height: 0.21521842355175688}
- {id: 4, label: BODY, length: 0.0166094352609502, volume: 0.01929712460063898, height: 0.819088319088319}
- {id: 5, label: ARM_B, length: 0.15149315958553897, volume: 0.08306709265175717,
  height: 0.6899335232668564}
- {id: 6, label: HEAD, length: 0.08052818159848502, volume: 0.1153993610223642, height: 0.9166666666666666}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
