id: syn-4466
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1095
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.30115016268340755, volume: 0.5093945720250522,
  height: 0.7774971941638606}
- {id: 1, label: LEG_B, length: 0.36651520762370365, volume: 0.23695198329853862,
  height: 0.24084362139917692}
- {id: 2, label: LEG_A, length: 0.3323346296928888, volume: 0.2536534446764092, height: 0.2917917917917918}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
