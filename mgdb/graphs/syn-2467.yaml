id: syn-2467
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_r+arm_on_body_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.2485815657014863, volume: 0.1103345374587718, height: 0.8294573643410853}
- {id: 1, label: LEG_B, length: 0.2556869100285446, volume: 0.24477776032668447, height: 0.4242248062015504}
- {id: 2, label: BODY_ARM, length: 0.09655427694694894, volume: 0.19813098790639233,
  height: 0.6099806201550388}
- {id: 3, label: HEAD_UPARM, length: 0.11324285025886711, volume: 0.19373331239202135,
  height: 0.8023255813953488}
- {id: 4, label: LEG_A, length: 0.28593439706415297, volume: 0.25302340191613004,
  height: 0.24501072076529765}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
