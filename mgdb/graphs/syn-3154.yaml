id: syn-3154
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_r+arms_forward+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_r
  left_arm_pose: arms_forward
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.24947346749909857, volume: 0.21957466625271654,
  height: 0.46128700849911264}
- {id: 1, label: BODY_ARM, length: 0.08679394159825109, volume: 0.18658801614405465,
  height: 0.6807228915662652}
- {id: 2, label: LEG_A, length: 0.32160839120822515, volume: 0.2963365414467557, height: 0.2842799770510614}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.10964742710686551, volume: 0.19885128841974545,
  height: 0.8913548932572396}
- {id: 4, label: ARM_A, length: 0.23247677258755975, volume: 0.09864948773672773,
  height: 0.8504287419950071}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
