id: syn-2433
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LOWARM_A, length: 0.1645878237716282, volume: 0.11421961974987349,
  height: 0.5761403508771931}
- {id: 1, label: LEG_B, length: 0.213319030608797, volume: 0.2239572037880431, height: 0.2868838763575606}
- {id: 2, label: HEAD_UPARM, length: 0.11163184701628814, volume: 0.20002891635943035,
  height: 0.8505523066926576}
- {id: 3, label: BODY, length: 0.03217825292392218, volume: 0.03086821369189619, height: 0.6408382066276803}
- {id: 4, label: UNLABELED, length: 0.01805763547528788, volume: 0.00925323501771127,
  height: 0.5721247563352826}
- {id: 5, label: LEG_A, length: 0.2467706205662589, volume: 0.3155497722836695, height: 0.3055930424351477}
- {id: 6, label: ARM_A, length: 0.21345478963781778, volume: 0.10612303910937614,
  height: 0.817878028404344}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
