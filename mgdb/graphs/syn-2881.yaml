id: syn-2881
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.19202918287782927, volume: 0.10334540805454932,
  height: 0.8256259204712811}
- {id: 1, label: LEG_B, length: 0.27123312015564427, volume: 0.26432985297251227,
  height: 0.23519693365054184}
- {id: 2, label: BODY, length: 0.07907446200715425, volume: 0.15203494566375453, height: 0.5775486827033219}
- {id: 3, label: HEAD_UPARM, length: 0.08627695801780177, volume: 0.15352652887278925,
  height: 0.7519708914493632}
- {id: 4, label: ARM_A, length: 0.10873649484606494, volume: 0.08672490943959088,
  height: 0.6126656848306331}
- {id: 5, label: LEG_A, length: 0.26264978209550555, volume: 0.24003835499680373,
  height: 0.24749281155761274}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
