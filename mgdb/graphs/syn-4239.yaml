id: syn-4239
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 270
nodes:
- {id: 0, label: LOWBODY, length: 0.06759923203360071, volume: 0.03131364562118126,
  height: 0.711267605633803}
- {id: 1, label: ARM_A, length: 0.16288874944359033, volume: 0.0975050916496945, height: 0.6811267605633802}
- {id: 2, label: ARM_B, length: 0.14706797578860223, volume: 0.0835030549898167, height: 0.7705119606528056}
- {id: 3, label: LOWARM_A, length: 0.0394181428779078, volume: 0.0350050916496945,
  height: 0.681924882629108}
- {id: 4, label: UNLABELED, length: 0.01951821564570782, volume: 0.009419551934826883,
  height: 0.7879499217527386}
- {id: 5, label: HEAD, length: 0.08231566436732946, volume: 0.10730651731160895, height: 0.9077800134138164}
- {id: 6, label: BODY, length: 0.031670895143979465, volume: 0.030804480651731157,
  height: 0.7338028169014087}
- {id: 7, label: LEG_A, length: 0.14445950412474698, volume: 0.0660641547861507, height: 0.11716676872831189}
- {id: 8, label: BODY_LEGS, length: 0.19507548348122952, volume: 0.48116089613034624,
  height: 0.4926548538543087}
- {id: 9, label: LEG_B, length: 0.10998613709330564, volume: 0.05791751527494908,
  height: 0.14814814814814814}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 6]
- [6, 8]
- [7, 8]
- [7, 9]
- [8, 9]
