id: syn-2185
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 1
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2526121382735254, volume: 0.22987645076750282, height: 0.28586431421970165}
- {id: 1, label: ARM_A, length: 0.18589988223887388, volume: 0.12691875701984276,
  height: 0.8420789605197403}
- {id: 2, label: BODY, length: 0.10012438669791755, volume: 0.22643204792212657, height: 0.7458400429414923}
- {id: 3, label: HEAD_UPARM, length: 0.2127085656593083, volume: 0.19850243354548858,
  height: 0.9590792838874681}
- {id: 4, label: LEG_A, length: 0.24865502713037488, volume: 0.2182703107450393, height: 0.2915727321524422}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
