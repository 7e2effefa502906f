id: syn-3318
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.01744572362848587, volume: 0.0007596564015660609,
  height: 0.4829059829059828}
- {id: 1, label: ARM_B, length: 0.1664243526576975, volume: 0.11055922398176823, height: 0.686965811965812}
- {id: 2, label: UNLABELED, length: 0.01989096858618945, volume: 0.0008765266171916087,
  height: 0.502136752136752}
- {id: 3, label: LEG_B, length: 0.2452703457827888, volume: 0.2461871092152165, height: 0.2546153846153847}
- {id: 4, label: BODY, length: 0.07513968187562352, volume: 0.16542979021796295, height: 0.6666666666666666}
- {id: 5, label: HEAD, length: 0.08967718899595964, volume: 0.13182960322561793, height: 0.8846153846153847}
- {id: 6, label: LEG_A, length: 0.21255453406937283, volume: 0.24577806346052708,
  height: 0.28689458689458686}
- {id: 7, label: ARM_A, length: 0.17359720440388254, volume: 0.0985800268801496, height: 0.7469834087481146}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
