id: syn-2925
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l+head_on_shoulder_l+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: LEG_B, length: 0.26664802409684046, volume: 0.24447686536056693,
  height: 0.30388357874795485}
- {id: 1, label: ARM_A, length: 0.15698827320730024, volume: 0.1012922050854523, height: 0.7920433996383364}
- {id: 2, label: BODY, length: 0.08717577617671284, volume: 0.20185493955814926, height: 0.7273792780121894}
- {id: 3, label: HEAD_UPARM, length: 0.21556082492584466, volume: 0.2027928303459775,
  height: 0.962025316455696}
- {id: 4, label: LEG_A, length: 0.2736271015933017, volume: 0.24958315964985414, height: 0.2887861084063615}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
