id: syn-1721
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.20115368804033318, volume: 0.11425381466319313,
  height: 0.848421926910299}
- {id: 1, label: BODY_ARM, length: 0.09138621078214847, volume: 0.20971343505768514,
  height: 0.6099806201550388}
- {id: 2, label: LEG_B, length: 0.2973641174309379, volume: 0.24264979531075548, height: 0.26170865633074936}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.11237157058614039, volume: 0.20487532564197988,
  height: 0.8023255813953489}
- {id: 4, label: LEG_A, length: 0.29772441316043996, volume: 0.22850762932638627,
  height: 0.2452581230413986}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
