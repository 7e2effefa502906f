id: syn-3772
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 660
nodes:
- {id: 0, label: ARM_B, length: 0.12240854665432715, volume: 0.10103066547906858,
  height: 0.6451388888888889}
- {id: 1, label: LEG_B, length: 0.21289590462779587, volume: 0.13449548288586335,
  height: 0.1778322440087146}
- {id: 2, label: BODY_LEGS, length: 0.16055106090487054, volume: 0.36455019722611015,
  height: 0.5899216524216524}
- {id: 3, label: UNLABELED, length: 0.014484590993753996, volume: 0.007252831149001145,
  height: 0.7777777777777777}
- {id: 4, label: HEAD_UPARM, length: 0.08904990882639567, volume: 0.1575264028502354,
  height: 0.8958333333333334}
- {id: 5, label: LEG_A, length: 0.22706944764226694, volume: 0.1339865122789159, height: 0.1727513227513227}
- {id: 6, label: ARM_A, length: 0.14339609559560074, volume: 0.10026720956864742,
  height: 0.6844907407407407}
- {id: 7, label: UNLABELED, length: 0.030144444754989102, volume: 0.0008906985621580353,
  height: 0.542824074074074}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
