id: syn-0731
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.15813486499389617, volume: 0.08212885154061626,
  height: 0.6826229508196722}
- {id: 1, label: BODY, length: 0.026391755100614214, volume: 0.03697478991596639,
  height: 0.7693989071038252}
- {id: 2, label: HEAD, length: 0.07709806109490906, volume: 0.11708683473389356, height: 0.901639344262295}
- {id: 3, label: LEG_B, length: 0.2334326797551149, volume: 0.2405602240896359, height: 0.26303352532860724}
- {id: 4, label: LOWBODY, length: 0.07142709667794861, volume: 0.17927170868347342,
  height: 0.6316029143897995}
- {id: 5, label: ARM_A, length: 0.19428891675746032, volume: 0.1084593837535014, height: 0.8349405335904854}
- {id: 6, label: LEG_A, length: 0.23922662562005678, volume: 0.23551820728291317,
  height: 0.2693589230974276}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
