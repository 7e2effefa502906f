id: syn-4700
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 105
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2777843480845242, volume: 0.39949969576093575,
  height: 0.7786885245901639}
- {id: 1, label: LEG_B, length: 0.36597123383331526, volume: 0.30937732404840784,
  height: 0.27094717668488155}
- {id: 2, label: LEG_A, length: 0.3562444180821606, volume: 0.29112298019065647, height: 0.29896462467644513}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
