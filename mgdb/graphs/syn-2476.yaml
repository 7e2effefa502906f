id: syn-2476
topology: ARM*2+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19180467973879264, volume: 0.10639416935908032,
  height: 0.8459108459108461}
- {id: 1, label: LEG_B, length: 0.2599663173103264, volume: 0.2490795702156436, height: 0.2683982683982684}
- {id: 2, label: BODY, length: 0.01281359223196329, volume: 0.012848448418363514,
  height: 0.7662337662337662}
- {id: 3, label: HEAD_UPARM, length: 0.101313554995684, volume: 0.15996693966488842,
  height: 0.8954203691045793}
- {id: 4, label: BODY_ARM, length: 0.0794393848051401, volume: 0.1564354947779698,
  height: 0.6623376623376622}
- {id: 5, label: LEG_A, length: 0.2595297047427534, volume: 0.22601247276279213, height: 0.2683982683982684}
- {id: 6, label: ARM_A, length: 0.09513276617534024, volume: 0.08926290480126231,
  height: 0.7219251336898395}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
