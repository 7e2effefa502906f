id: syn-4443
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2910
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2910
nodes:
- {id: 0, label: LEG_B, length: 0.23145563171461359, volume: 0.16653635652853796,
  height: 0.23796122576610376}
- {id: 1, label: LOWBODY, length: 0.1473436806391489, volume: 0.3610893927547564,
  height: 0.6477646285338594}
- {id: 2, label: LEG_A, length: 0.23014487951658522, volume: 0.1717487620536878, height: 0.2215265354800238}
- {id: 3, label: ARM_B, length: 0.1729821652922345, volume: 0.09082616627573627, height: 0.901414677276746}
- {id: 4, label: BODY, length: 0.01810879143946468, volume: 0.01172791243158718, height: 0.831908831908832}
- {id: 5, label: HEAD, length: 0.07802571203689007, volume: 0.10346624967422466, height: 0.9230769230769229}
- {id: 6, label: ARM_A, length: 0.12193913936106292, volume: 0.09460516028146991,
  height: 0.802991452991453}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
