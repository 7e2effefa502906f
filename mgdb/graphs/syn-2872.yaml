id: syn-2872
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.21255665138621033, volume: 0.10196245733788396,
  height: 0.8256259204712811}
- {id: 1, label: LEG_B, length: 0.30456421798664957, volume: 0.2591723549488055, height: 0.23519693365054184}
- {id: 2, label: BODY_ARM, length: 0.08601086175888314, volume: 0.2044581911262799,
  height: 0.5820446735395189}
- {id: 3, label: HEAD_UPARM, length: 0.1000722042099908, volume: 0.18344709897610925,
  height: 0.7474226804123711}
- {id: 4, label: LEG_A, length: 0.29679606465826613, volume: 0.2509598976109215, height: 0.24749281155761274}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
