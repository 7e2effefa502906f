id: syn-3846
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_A, length: 0.14540338437216363, volume: 0.12298387096774192,
  height: 0.5891706924315621}
- {id: 1, label: LEG_A, length: 0.19254203720322466, volume: 0.11743951612903224,
  height: 0.22965768799102138}
- {id: 2, label: LEG_B, length: 0.05125488206299901, volume: 0.08492943548387095,
  height: 0.5069444444444444}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11277983786705187, volume: 0.24949596774193547,
  height: 0.8812500000000001}
- {id: 4, label: LOWBODY, length: 0.03823535480370844, volume: 0.06968245967741934,
  height: 0.6097883597883598}
- {id: 5, label: BODY, length: 0.04045347782572749, volume: 0.055695564516129024,
  height: 0.701388888888889}
- {id: 6, label: ARM_B, length: 0.13993566771105945, volume: 0.08971774193548386,
  height: 0.6805555555555556}
- {id: 7, label: LEG_A, length: 0.2264022735835667, volume: 0.2084173387096774, height: 0.2712742504409171}
- {id: 8, label: UNLABELED, length: 0.052993084570498644, volume: 0.0016381048387096773,
  height: 0.5185185185185185}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [6, 8]
