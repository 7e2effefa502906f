id: syn-2886
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.21682471000479095, volume: 0.09951198811797156,
  height: 0.8903273809523811}
- {id: 1, label: LEG_B, length: 0.25587740228703765, volume: 0.25790367069806913,
  height: 0.27050264550264547}
- {id: 2, label: BODY, length: 0.07542031152501573, volume: 0.14120517716953107, height: 0.6729910714285716}
- {id: 3, label: HEAD_UPARM, length: 0.09573049437788235, volume: 0.16878845745809462,
  height: 0.8866071428571428}
- {id: 4, label: LEG_A, length: 0.25285838113530096, volume: 0.24708253766178653,
  height: 0.27050264550264547}
- {id: 5, label: ARM_A, length: 0.1032887006699724, volume: 0.085508168894547, height: 0.7139724310776943}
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
