id: syn-2488
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together+upper_arm_on_body_l+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.2840363192472385, volume: 0.10702366504854367, height: 0.7711993888464477}
- {id: 1, label: BODY, length: 0.042828112634986516, volume: 0.04399271844660194,
  height: 0.7467532467532467}
- {id: 2, label: HEAD_UPARM, length: 0.13261195367237472, volume: 0.16588288834951456,
  height: 0.8896103896103896}
- {id: 3, label: BODY_LEGS, length: 0.4325787198867227, volume: 0.6064168689320388,
  height: 0.33333333333333337}
- {id: 4, label: ARM_A, length: 0.10794489455867745, volume: 0.07668385922330097,
  height: 0.7040816326530613}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
