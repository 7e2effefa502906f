id: syn-4460
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 15
nodes:
- {id: 0, label: LEG_B, length: 0.33925883672203977, volume: 0.19674018956506334,
  height: 0.2583638583638584}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.3035608375889286, volume: 0.5928780228541057,
  height: 0.7711399711399709}
- {id: 2, label: LEG_A, length: 0.3571803256890318, volume: 0.2103817875808309, height: 0.24576074332171893}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
