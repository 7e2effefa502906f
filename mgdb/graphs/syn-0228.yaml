id: syn-0228
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_r+t_pose+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_r
  left_arm_pose: t_pose
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1724981535386799, volume: 0.10134291068082449, height: 0.8281124497991966}
- {id: 1, label: HEAD, length: 0.0780368234970775, volume: 0.11352279825109308, height: 0.776355421686747}
- {id: 2, label: LEG_B, length: 0.2495597481626638, volume: 0.25171767645221743, height: 0.2252488213724462}
- {id: 3, label: BODY, length: 0.09260240581364525, volume: 0.22142410993129297, height: 0.5669737774627923}
- {id: 4, label: ARM_A, length: 0.17507287695531484, volume: 0.09868831980012494,
  height: 0.7207009857612268}
- {id: 5, label: LEG_A, length: 0.2322299920326186, volume: 0.21330418488444727, height: 0.23493975903614459}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
