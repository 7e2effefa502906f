id: syn-4250
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_B, length: 0.1715222658570462, volume: 0.08528513238289208, height: 0.7771929824561402}
- {id: 1, label: LEG_B, length: 0.18395720858607925, volume: 0.11303462321792263,
  height: 0.17913925438596495}
- {id: 2, label: HEAD, length: 0.08782530937463662, volume: 0.1129073319755601, height: 0.9067251461988303}
- {id: 3, label: LEG_A, length: 0.195300122628218, volume: 0.1293279022403259, height: 0.19807583474816073}
- {id: 4, label: BODY_LEGS, length: 0.17978202035247148, volume: 0.4607942973523422,
  height: 0.586111111111111}
- {id: 5, label: ARM_A, length: 0.18161307320154838, volume: 0.09865071283095724,
  height: 0.7644574398960363}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
