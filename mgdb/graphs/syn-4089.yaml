id: syn-4089
topology: BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 210
nodes:
- {id: 0, label: HEAD_UPARMS_BODY, length: 0.12025653041196362, volume: 0.19485294117647062,
  height: 0.8767123287671234}
- {id: 1, label: BODY_ARM, length: 0.11370821212980727, volume: 0.257843137254902,
  height: 0.6432312651087833}
- {id: 2, label: BODY_ARM, length: 0.20232833723139765, volume: 0.18112745098039215,
  height: 0.6923923679060665}
- {id: 3, label: LEG_B, length: 0.28338669174182074, volume: 0.19301470588235295,
  height: 0.2296966731898238}
- {id: 4, label: LEG_A, length: 0.28032022848501065, volume: 0.17316176470588238,
  height: 0.2521404109589041}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
