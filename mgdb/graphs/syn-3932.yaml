id: syn-3932
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2730
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2730
nodes:
- {id: 0, label: BODY_LEGS, length: 0.13933092876264697, volume: 0.3549695740365112,
  height: 0.7933646812957156}
- {id: 1, label: LEG_A, length: 0.2213054453792028, volume: 0.15682048681541583, height: 0.3027828191167574}
- {id: 2, label: LEG_B, length: 0.19818819802853452, volume: 0.1520030425963489, height: 0.35793821839080464}
- {id: 3, label: BODY, length: 0.03024799150003463, volume: 0.0385395537525355, height: 0.9068965517241379}
- {id: 4, label: ARM_A, length: 0.16859837947248896, volume: 0.10991379310344829,
  height: 0.7982120051085569}
- {id: 5, label: ARM_B, length: 0.16085389579124976, volume: 0.0815162271805274, height: 0.7931034482758621}
- {id: 6, label: HEAD, length: 0.08147516106584249, volume: 0.10623732251521298, height: 0.9495073891625615}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
