id: syn-3471
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18116467106737127, volume: 0.11034275405892964,
  height: 0.737037037037037}
- {id: 1, label: LEG_B, length: 0.24777218452179056, volume: 0.2454600120264582, height: 0.27858293075684387}
- {id: 2, label: BODY, length: 0.08380090192452715, volume: 0.15213469633193025, height: 0.6489197530864198}
- {id: 3, label: HEAD_UPARM, length: 0.10769187300902751, volume: 0.15754660252555622,
  height: 0.8820987654320988}
- {id: 4, label: LEG_A, length: 0.26970084176399195, volume: 0.23529765484064943,
  height: 0.2505446623093681}
- {id: 5, label: ARM_A, length: 0.10986952771329164, volume: 0.09921828021647625,
  height: 0.7078189300411523}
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
