id: syn-3782
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 990
nodes:
- {id: 0, label: LEG_B, length: 0.29962972760330675, volume: 0.2301114278310443, height: 0.26764539808018056}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.14757195252858987, volume: 0.2763669344389738,
  height: 0.8571428571428572}
- {id: 2, label: BODY_ARM, length: 0.0840261952200013, volume: 0.14161699922259652,
  height: 0.6363636363636364}
- {id: 3, label: LEG_A, length: 0.34043107325426836, volume: 0.23490541591085773,
  height: 0.2685714285714285}
- {id: 4, label: ARM_A, length: 0.12834105139383367, volume: 0.11699922259652759,
  height: 0.641831852358168}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
