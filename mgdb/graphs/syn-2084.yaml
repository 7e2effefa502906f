id: syn-2084
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_A, length: 0.19022013874431365, volume: 0.11674132138857783,
  height: 0.895099765258216}
- {id: 1, label: BODY, length: 0.08188271028473723, volume: 0.18673012318029114, height: 0.6132629107981221}
- {id: 2, label: LEG_B, length: 0.25265062213525313, volume: 0.24878686076894363,
  height: 0.25417622011136587}
- {id: 3, label: HEAD_UPARM, length: 0.23888880375648347, volume: 0.2240574841358716,
  height: 0.8813189212796159}
- {id: 4, label: LEG_A, length: 0.2363577250792124, volume: 0.2236842105263158, height: 0.2655935613682093}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
