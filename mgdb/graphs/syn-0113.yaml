id: syn-0113
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17524097850477, volume: 0.10750349541711979, height: 0.8303872053872053}
- {id: 1, label: LEG_B, length: 0.2365102229841016, volume: 0.21562839832219977, height: 0.26422764227642276}
- {id: 2, label: BODY, length: 0.0891721620950375, volume: 0.21423023147428927, height: 0.6535947712418301}
- {id: 3, label: HEAD, length: 0.07746175464034728, volume: 0.11263010719279168, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.24780094662324778, volume: 0.2462327171042411, height: 0.25966183574879215}
- {id: 5, label: ARM_A, length: 0.17381393515249577, volume: 0.1037750504893584, height: 0.8308080808080808}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
