id: syn-2927
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_r+head_on_shoulder_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.1694222310333803, volume: 0.10065208245687843, height: 0.8763095238095236}
- {id: 1, label: LEG_B, length: 0.23263830215924675, volume: 0.24106015986537652,
  height: 0.47003546099290755}
- {id: 2, label: BODY, length: 0.08007590582145231, volume: 0.19446781657551537, height: 0.7125}
- {id: 3, label: HEAD_UPARM, length: 0.25489198782040917, volume: 0.21234749684476234,
  height: 0.9592881944444444}
- {id: 4, label: LEG_A, length: 0.26297157316551145, volume: 0.2514724442574674, height: 0.277437106918239}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
