id: syn-0440
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.05010734822103422, volume: 0.004112109079103993,
  height: 0.9827882960413081}
- {id: 1, label: ARM_A, length: 0.17712055983174824, volume: 0.09836597770804027,
  height: 0.8466172381835033}
- {id: 2, label: BODY_ARM, length: 0.11609936628503005, volume: 0.27702629585542693,
  height: 0.6204819277108433}
- {id: 3, label: HEAD_UPARM, length: 0.08792848208546009, volume: 0.1544205172600368,
  height: 0.8072289156626506}
- {id: 4, label: LEG_B, length: 0.28568324581181304, volume: 0.23200952277892006,
  height: 0.2538152610441766}
- {id: 5, label: LEG_A, length: 0.2830609977649144, volume: 0.23406557731847205, height: 0.2540829986613118}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
