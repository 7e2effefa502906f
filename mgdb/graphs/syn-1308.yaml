id: syn-1308
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.164908631646542, volume: 0.10541466758053462, height: 0.8065789473684212}
- {id: 1, label: HEAD, length: 0.08143646251845463, volume: 0.12241261137765594, height: 0.9004934210526315}
- {id: 2, label: BODY, length: 0.08109901929586867, volume: 0.19342015078821112, height: 0.6850877192982456}
- {id: 3, label: ARM_A, length: 0.15996391279264505, volume: 0.08608636052090474,
  height: 0.8038415003024805}
- {id: 4, label: LEG_B, length: 0.24223280922907356, volume: 0.2538725154215216, height: 0.29059350503919373}
- {id: 5, label: LEG_A, length: 0.2363139493659044, volume: 0.23632625085675124, height: 0.29031354983202684}
- {id: 6, label: UNLABELED, length: 0.0340452151515119, volume: 0.0024674434544208366,
  height: 0.7375730994152047}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
