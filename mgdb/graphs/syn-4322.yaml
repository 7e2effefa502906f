id: syn-4322
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 420
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.11212456941700247, volume: 0.14292866082603256,
  height: 0.9121621621621623}
- {id: 1, label: ARM_A, length: 0.1694597640577527, volume: 0.07847309136420526, height: 0.7175675675675676}
- {id: 2, label: UNLABELED, length: 0.020204701370391397, volume: 0.00625782227784731,
  height: 0.8108108108108107}
- {id: 3, label: ARM_B, length: 0.19578773340738923, volume: 0.10300375469336673,
  height: 0.7162162162162162}
- {id: 4, label: BODY_LEGS, length: 0.5024232317474642, volume: 0.6693366708385483,
  height: 0.3679833679833679}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
