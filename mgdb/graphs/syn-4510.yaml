id: syn-4510
topology: BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 15
nodes:
- {id: 0, label: LEG_A, length: 0.2765737528986044, volume: 0.15102404274265363, height: 0.20243531202435316}
- {id: 1, label: LOWARM_A, length: 0.12757587774974458, volume: 0.1068566340160285,
  height: 0.6}
- {id: 2, label: LEG_B, length: 0.26470589190087573, volume: 0.1419412288512912, height: 0.21394037066881552}
- {id: 3, label: BODY_LEGS, length: 0.0825592895989604, volume: 0.13374888691006234,
  height: 0.5205479452054794}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.24858518785181472, volume: 0.4664292074799644,
  height: 0.8020326999558107}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
