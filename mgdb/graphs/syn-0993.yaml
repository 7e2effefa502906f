id: syn-0993
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.031000736083494383, volume: 0.0032435354536444728,
  height: 0.848090277777778}
- {id: 1, label: ARM_B, length: 0.15246022668808165, volume: 0.1011802865122984, height: 0.8452380952380952}
- {id: 2, label: UNLABELED, length: 0.023130846294878674, volume: 0.0015316695197765565,
  height: 0.8520833333333332}
- {id: 3, label: BODY, length: 0.0627599431614069, volume: 0.15722137129471123, height: 0.6497395833333334}
- {id: 4, label: HEAD, length: 0.08050886577826043, volume: 0.13848094422920984, height: 0.8818359374999999}
- {id: 5, label: LEG_B, length: 0.22619280921439386, volume: 0.2529056671772232, height: 0.27972560975609756}
- {id: 6, label: ARM_A, length: 0.1528394621852907, volume: 0.10271195603207496, height: 0.8452380952380955}
- {id: 7, label: LEG_A, length: 0.21697552821582028, volume: 0.238039463014686, height: 0.29910714285714274}
- {id: 8, label: UNLABELED, length: 0.023130846294878677, volume: 0.0015316695197765565,
  height: 0.8520833333333332}
- {id: 9, label: UNLABELED, length: 0.03100073608349437, volume: 0.003153437246598793,
  height: 0.848090277777778}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 6]
- [5, 7]
- [6, 8]
- [6, 9]
- [8, 9]
