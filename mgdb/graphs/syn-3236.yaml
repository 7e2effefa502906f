id: syn-3236
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together+reach_side_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
  left_arm_pose: reach_side_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.2538775993436151, volume: 0.10223546944858419, height: 0.584352773826458}
- {id: 1, label: BODY_LEGS, length: 0.400263537886455, volume: 0.6839046199701937,
  height: 0.3267871170463472}
- {id: 2, label: UNLABELED, length: 0.014840094503257822, volume: 0.004843517138599106,
  height: 0.6842105263157895}
- {id: 3, label: HEAD, length: 0.10978371690046174, volume: 0.11214605067064083, height: 0.7736842105263159}
- {id: 4, label: ARM_A, length: 0.22123505136621038, volume: 0.0968703427719821, height: 0.8424448217317488}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
