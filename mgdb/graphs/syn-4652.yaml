id: syn-4652
topology: FULL+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 105
nodes:
- {id: 0, label: LEG_B, length: 0.2951634888791308, volume: 0.11979314253329555, height: 0.17782240071396702}
- {id: 1, label: FULL, length: 0.42042611823099935, volume: 0.7667894587701899, height: 0.7002625888168057}
- {id: 2, label: LEG_A, length: 0.2844103928898699, volume: 0.1134173986965146, height: 0.21285140562248997}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
