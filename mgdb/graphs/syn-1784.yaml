id: syn-1784
topology: BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 1
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.08355870392837036, volume: 0.10263634534111489,
  height: 0.5821917808219179}
- {id: 1, label: BODY_LEGS, length: 0.12996770389031845, volume: 0.2391829341919903,
  height: 0.4863013698630137}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.2685018481195, volume: 0.4351982290199235,
  height: 0.7945205479452054}
- {id: 3, label: LEG_B, length: 0.2407289853780103, volume: 0.11400684242302273, height: 0.2054794520547945}
- {id: 4, label: LEG_A, length: 0.27724275868380077, volume: 0.10897564902394848,
  height: 0.1689497716894977}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
