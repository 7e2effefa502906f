id: syn-4599
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 105
nodes:
- {id: 0, label: HEAD_BODY_UPARMS, length: 0.15026526733128281, volume: 0.30873671782762696,
  height: 0.8571428571428572}
- {id: 1, label: BODY_ARM, length: 0.08192788394208084, volume: 0.13060802833530108,
  height: 0.6428571428571428}
- {id: 2, label: ARM_A, length: 0.16703040688857473, volume: 0.09821428571428571,
  height: 0.6316883116883116}
- {id: 3, label: LEG_A, length: 0.30906591408609835, volume: 0.24793388429752067,
  height: 0.28030303030303033}
- {id: 4, label: LEG_B, length: 0.2917105277519633, volume: 0.21450708382526565, height: 0.27410886985355065}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
