id: syn-4519
topology: FULL+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 195
nodes:
- {id: 0, label: LEG_A, length: 0.09488881233923341, volume: 0.11361887663503464,
  height: 0.44117647058823534}
- {id: 1, label: FULL, length: 0.29026144136183424, volume: 0.604428485936565, height: 0.7573529411764706}
- {id: 2, label: LEG_B, length: 0.24745584962342326, volume: 0.08591946652987947,
  height: 0.16285403050108935}
- {id: 3, label: LEG_A, length: 0.12289928659603692, volume: 0.11165256048559462,
  height: 0.4264705882352941}
- {id: 4, label: LEG_B, length: 0.24449461007947215, volume: 0.08438061041292641,
  height: 0.1905637254901961}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
