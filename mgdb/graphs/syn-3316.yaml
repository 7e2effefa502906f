id: syn-3316
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15651375341058424, volume: 0.11529204578808337,
  height: 0.6928791701710121}
- {id: 1, label: LEG_B, length: 0.2116703253350799, volume: 0.1893161138831817, height: 0.2621951219512195}
- {id: 2, label: LEG_A, length: 0.23511863158923108, volume: 0.20170237745817438,
  height: 0.2345614945511157}
- {id: 3, label: BODY, length: 0.10103039502916848, volume: 0.2622835339007925, height: 0.6345334881920249}
- {id: 4, label: UNLABELED, length: 0.015377921595846358, volume: 0.007455239213384209,
  height: 0.7804878048780488}
- {id: 5, label: HEAD, length: 0.0833156088137641, volume: 0.12145582624009395, height: 0.9019607843137256}
- {id: 6, label: ARM_A, length: 0.19697336422632583, volume: 0.10249486351629, height: 0.8223149336756526}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
