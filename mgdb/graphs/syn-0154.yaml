id: syn-0154
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: a_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17610034887342854, volume: 0.09790135293490997,
  height: 0.7394393241167436}
- {id: 1, label: LEG_B, length: 0.24678119243466265, volume: 0.25982742090124633,
  height: 0.27050264550264547}
- {id: 2, label: BODY, length: 0.07493806605296942, volume: 0.18312559923298175, height: 0.6796218487394958}
- {id: 3, label: HEAD, length: 0.07823309601010088, volume: 0.11143070203472888, height: 0.9037114845938377}
- {id: 4, label: LEG_A, length: 0.24678119243466265, volume: 0.24896132949824223,
  height: 0.27050264550264547}
- {id: 5, label: ARM_A, length: 0.17716610419417606, volume: 0.09875359539789069,
  height: 0.7412574404761904}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
