id: syn-0075
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2398193076534163, volume: 0.11039590865003085, height: 0.8381849315068493}
- {id: 1, label: BODY_LEGS, length: 0.4015276403290996, volume: 0.6641389648179172,
  height: 0.3771846953235711}
- {id: 2, label: HEAD, length: 0.11883374436406785, volume: 0.11815536548805218, height: 0.896404109589041}
- {id: 3, label: ARM_A, length: 0.2398193076534163, volume: 0.10730976104399963, height: 0.8381849315068493}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
