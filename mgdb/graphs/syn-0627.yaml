id: syn-0627
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.18874990598953267, volume: 0.11449590715987981,
  height: 0.7640692640692641}
- {id: 1, label: LEG_B, length: 0.24435172849030432, volume: 0.2586260491140815, height: 0.26279461279461286}
- {id: 2, label: BODY, length: 0.07294671639246482, volume: 0.1599834214071081, height: 0.6181818181818182}
- {id: 3, label: HEAD_UPARM, length: 0.2498644226405594, volume: 0.21386384830587507,
  height: 0.9336441336441336}
- {id: 4, label: LEG_A, length: 0.24408722648713874, volume: 0.2530307740130557, height: 0.26748566748566754}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
