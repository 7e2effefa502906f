id: syn-1764
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 2
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2987291771525045, volume: 0.24229920353133097, height: 0.25986842105263164}
- {id: 1, label: ARM_A, length: 0.2094595751876746, volume: 0.10229344592649457, height: 0.6953748006379586}
- {id: 2, label: BODY_ARM, length: 0.09775102680551306, volume: 0.24872852893196432,
  height: 0.6710526315789473}
- {id: 3, label: LEG_A, length: 0.2881647074638421, volume: 0.2231071874100374, height: 0.28289473684210525}
- {id: 4, label: HEAD_UPARM, length: 0.10589551339046564, volume: 0.18357163420017275,
  height: 0.888157894736842}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
