id: syn-4708
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2445
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2445
nodes:
- {id: 0, label: LEG_A, length: 0.25418084260191137, volume: 0.15053050397877984,
  height: 0.2052845528455285}
- {id: 1, label: BODY_LEGS, length: 0.2361496728888371, volume: 0.48703212496315945,
  height: 0.6411564625850339}
- {id: 2, label: LEG_B, length: 0.26341539474117287, volume: 0.14264662540524609,
  height: 0.21489621489621488}
- {id: 3, label: HEAD_UPARM, length: 0.10156052377246705, volume: 0.14935160624815796,
  height: 0.9166666666666666}
- {id: 4, label: ARM_A, length: 0.1446935659956116, volume: 0.07043913940465664, height: 0.7196969696969696}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
