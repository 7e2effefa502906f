id: syn-0647
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l+a_pose+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
  left_arm_pose: a_pose
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.15615324851727, volume: 0.09063444108761329, height: 0.810648148148148}
- {id: 1, label: BODY, length: 0.014754275914909137, volume: 0.01734362761553094,
  height: 0.7901234567901235}
- {id: 2, label: HEAD, length: 0.07513045360279888, volume: 0.1145798366342173, height: 0.9027777777777778}
- {id: 3, label: LEG_B, length: 0.2388017638994733, volume: 0.2225579053373615, height: 0.2777777777777778}
- {id: 4, label: LOWBODY, length: 0.0802437393468585, volume: 0.21125657379433813,
  height: 0.6603009259259259}
- {id: 5, label: LEG_A, length: 0.24600532513126555, volume: 0.2379993286337697, height: 0.26697530864197516}
- {id: 6, label: ARM_A, length: 0.1889111935874246, volume: 0.10562828689716906, height: 0.7225209080047791}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
