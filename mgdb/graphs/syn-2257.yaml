id: syn-2257
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.03736085381865947, volume: 0.001470047776552738,
  height: 0.34931506849315064}
- {id: 1, label: UNLABELED, length: 0.020594481814072547, volume: 0.0013230429988974643,
  height: 0.3578767123287671}
- {id: 2, label: ARM_B, length: 0.1840309308875374, volume: 0.10025725836089673, height: 0.5343226788432269}
- {id: 3, label: HEAD, length: 0.08592182695559754, volume: 0.11708930540242557, height: 0.7111111111111111}
- {id: 4, label: LEG_B, length: 0.19826952657153907, volume: 0.24138184490995956,
  height: 0.22272957889396247}
- {id: 5, label: BODY, length: 0.06682283731769662, volume: 0.14399117971334066, height: 0.5011415525114155}
- {id: 6, label: ARM_A, length: 0.19010416364699975, volume: 0.10209481808158766,
  height: 0.8256278538812787}
- {id: 7, label: LEG_A, length: 0.2168953789878975, volume: 0.2923925027563396, height: 0.231915404950733}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
