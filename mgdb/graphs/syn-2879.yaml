id: syn-2879
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.2086415223285997, volume: 0.10153781335580367, height: 0.8391330891330891}
- {id: 1, label: LEG_B, length: 0.26006284989345774, volume: 0.2560564567095008, height: 0.27050264550264547}
- {id: 2, label: BODY, length: 0.07840964357671272, volume: 0.15135875289656628, height: 0.6733630952380953}
- {id: 3, label: HEAD_UPARM, length: 0.09278160624770924, volume: 0.1552559511270276,
  height: 0.8922305764411027}
- {id: 4, label: LEG_A, length: 0.25699444589376214, volume: 0.24541815883716034,
  height: 0.27050264550264547}
- {id: 5, label: ARM_A, length: 0.10310993205975846, volume: 0.09037286707394145,
  height: 0.7166666666666666}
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
