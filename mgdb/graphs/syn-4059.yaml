id: syn-4059
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2220
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2220
nodes:
- {id: 0, label: ARM_B, length: 0.14422726829993895, volume: 0.08580116340560551,
  height: 0.8052047455032529}
- {id: 1, label: LEG_B, length: 0.2593239585473397, volume: 0.2650713907985193, height: 0.26944821347806414}
- {id: 2, label: BODY, length: 0.016318230941693473, volume: 0.021020624008461133,
  height: 0.7197346600331674}
- {id: 3, label: HEAD, length: 0.09144745828653561, volume: 0.12414066631411953, height: 0.8578980099502488}
- {id: 4, label: LOWBODY, length: 0.06641618303557263, volume: 0.16248016922263356,
  height: 0.6111748947569843}
- {id: 5, label: ARM_A, length: 0.1648310146460692, volume: 0.09492332099418298, height: 0.8283582089552239}
- {id: 6, label: LEG_A, length: 0.25743588624285024, volume: 0.24656266525647808,
  height: 0.26246545052515186}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
