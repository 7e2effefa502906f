id: syn-0442
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_crossed
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
nodes:
- {id: 0, label: LEG_B, length: 0.3739894674701007, volume: 0.25774702786981096, height: 0.26785714285714285}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.25263355208224336, volume: 0.49425063340479436,
  height: 0.7857142857142857}
- {id: 2, label: LEG_A, length: 0.37337698044765594, volume: 0.24800233872539465,
  height: 0.26785714285714285}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
