id: syn-0423
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.159023008951248, volume: 0.10441226002020883, height: 0.8706896551724138}
- {id: 1, label: LEG_B, length: 0.2194427342839018, volume: 0.2390254855731447, height: 0.30147058823529416}
- {id: 2, label: LEG_A, length: 0.24629579246474867, volume: 0.24374087796115412,
  height: 0.28137254901960773}
- {id: 3, label: BODY, length: 0.09617952266885008, volume: 0.198832379027731, height: 0.6994485294117647}
- {id: 4, label: ARM_A, length: 0.2054766623102894, volume: 0.10037049511620073, height: 0.8933823529411766}
- {id: 5, label: HEAD, length: 0.07358227932096194, volume: 0.11361850230156056, height: 0.9230769230769232}
edges:
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
