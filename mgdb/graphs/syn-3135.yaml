id: syn-3135
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1900787781429469, volume: 0.10224457623301554, height: 0.7221289858547111}
- {id: 1, label: LEG_B, length: 0.23268455004386268, volume: 0.24825463553787255,
  height: 0.228749270569928}
- {id: 2, label: BODY, length: 0.08273913440063672, volume: 0.19465505592673224, height: 0.5778621812262617}
- {id: 3, label: HEAD, length: 0.07810861076722524, volume: 0.11410554763155921, height: 0.777205040091638}
- {id: 4, label: LEG_A, length: 0.23268455004386268, volume: 0.23789505292395466,
  height: 0.22855475588406923}
- {id: 5, label: ARM_A, length: 0.18370437660146585, volume: 0.10284513174686585,
  height: 0.8396334478808706}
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
