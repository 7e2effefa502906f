id: syn-4591
topology: BODY+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1005
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1005
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.21698735272289185, volume: 0.40615890574781377,
  height: 0.798780487804878}
- {id: 1, label: LEG_B, length: 0.30792678117223315, volume: 0.24613199790716794,
  height: 0.2706838833094213}
- {id: 2, label: BODY, length: 0.01661412378130752, volume: 0.01188429628522311, height: 0.5853658536585366}
- {id: 3, label: LOWARM_A, length: 0.13457340470240212, volume: 0.09701771432842514,
  height: 0.6213093709884469}
- {id: 4, label: LEG_A, length: 0.3238983376211654, volume: 0.23880708573137005, height: 0.2697274031563845}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
