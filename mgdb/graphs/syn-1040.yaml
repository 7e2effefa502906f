id: syn-1040
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_C, length: 0.3068075626763229, volume: 0.200777092659853, height: 0.8018237082066872}
- {id: 1, label: LEG_B, length: 0.2535738274697707, volume: 0.21538981332882845, height: 0.2785714285714286}
- {id: 2, label: BODY, length: 0.10271136967133634, volume: 0.214376214207281, height: 0.6793650793650794}
- {id: 3, label: HEAD, length: 0.07850067732134407, volume: 0.14536700734859362, height: 0.9131868131868133}
- {id: 4, label: LEG_A, length: 0.25840656286122593, volume: 0.22408987245544387,
  height: 0.26564625850340134}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
