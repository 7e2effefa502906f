id: syn-1885
topology: BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
nodes:
- {id: 0, label: LEG_B, length: 0.2692130680738268, volume: 0.1898074955826281, height: 0.7233044733044733}
- {id: 1, label: BODY, length: 0.09987110279086843, volume: 0.1514926067144053, height: 0.6623376623376623}
- {id: 2, label: HEAD, length: 0.10117042864569425, volume: 0.11624662884776342, height: 0.8953399541634834}
- {id: 3, label: BODY_LEGS, length: 0.26001624320507444, volume: 0.3561796707895471,
  height: 0.2547225501770956}
- {id: 4, label: LEG_A, length: 0.26972915728453617, volume: 0.1862735980656561, height: 0.7236652236652237}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
