id: syn-3832
topology: BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2460
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2460
nodes:
- {id: 0, label: LEG_B, length: 0.2591036514852243, volume: 0.1427842286589256, height: 0.20792338974157157}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.24683340793041006, volume: 0.42707668750797495,
  height: 0.7922077922077924}
- {id: 2, label: BODY_LEGS, length: 0.10629983959834478, volume: 0.1967589638892433,
  height: 0.5058275058275057}
- {id: 3, label: LOWARM_A, length: 0.12654012137382575, volume: 0.09327548806941431,
  height: 0.5887445887445887}
- {id: 4, label: LEG_A, length: 0.26122297961219504, volume: 0.14010463187444175,
  height: 0.21442099567099565}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
