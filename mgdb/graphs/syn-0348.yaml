id: syn-0348
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l+upper_arm_on_body_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.18364510416312393, volume: 0.0980955259975816, height: 0.8425394019737812}
- {id: 1, label: BODY, length: 0.01880621221468388, volume: 0.027357920193470376,
  height: 0.7686453576864536}
- {id: 2, label: LEG_B, length: 0.2931282825877792, volume: 0.2759975816203144, height: 0.27572136403380937}
- {id: 3, label: LOWBODY, length: 0.0634824206019228, volume: 0.12122128174123337,
  height: 0.665144596651446}
- {id: 4, label: HEAD_UPARM, length: 0.09743502023266798, volume: 0.154776299879081,
  height: 0.8969748858447488}
- {id: 5, label: LEG_A, length: 0.25271890625158566, volume: 0.24546553808948005,
  height: 0.4473772134981624}
- {id: 6, label: ARM_A, length: 0.09078405394823659, volume: 0.07708585247883917,
  height: 0.7111111111111114}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 6]
