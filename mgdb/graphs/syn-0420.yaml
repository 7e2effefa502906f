id: syn-0420
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2584889138765274, volume: 0.10409781890284205, height: 0.8456889605157133}
- {id: 1, label: BODY_LEGS, length: 0.38157429082956357, volume: 0.6717338620841595,
  height: 0.37079173438588336}
- {id: 2, label: HEAD, length: 0.10909384339629506, volume: 0.12007050011015644, height: 0.896404109589041}
- {id: 3, label: ARM_A, length: 0.25084295189761396, volume: 0.10409781890284205,
  height: 0.8455790784557907}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
