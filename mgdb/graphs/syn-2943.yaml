id: syn-2943
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23271740820322076, volume: 0.23856812933025406,
  height: 0.29122901517191846}
- {id: 1, label: ARM_B, length: 0.18954935337073645, volume: 0.10731331793687453,
  height: 0.8504167953071936}
- {id: 2, label: BODY, length: 0.07571698386744909, volume: 0.1892994611239415, height: 0.696078431372549}
- {id: 3, label: LEG_A, length: 0.2309308148055395, volume: 0.24418783679753656, height: 0.2796004477740463}
- {id: 4, label: HEAD, length: 0.07424831262293774, volume: 0.12063125481139339, height: 0.9046677215189872}
- {id: 5, label: ARM_A, length: 0.19683712713011656, volume: 0.1, height: 0.8785118863846866}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
