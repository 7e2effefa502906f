id: syn-2896
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+t_pose+hands_on_head+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: t_pose
  left_arm_pose: hands_on_head
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_A, length: 0.19227999416503938, volume: 0.10744940129278373,
  height: 0.81875}
- {id: 1, label: LEG_B, length: 0.23780398275907116, volume: 0.2580269153332627, height: 0.26421188630490955}
- {id: 2, label: HEAD_UPARM, length: 0.25808155745713274, volume: 0.2066334640245841,
  height: 0.8885088919288645}
- {id: 3, label: BODY, length: 0.07403048285968562, volume: 0.1806718236727774, height: 0.6689276485788114}
- {id: 4, label: LEG_A, length: 0.2378039827590712, volume: 0.24721839567659215, height: 0.26421188630490955}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
