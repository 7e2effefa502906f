id: syn-3254
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.026728741742589473, volume: 0.0009208103130755065,
  height: 0.9934065934065934}
- {id: 1, label: ARM_B, length: 0.18714924084353668, volume: 0.09507366482504605,
  height: 0.8347578347578347}
- {id: 2, label: BODY, length: 0.015764724404320703, volume: 0.02509208103130755,
  height: 0.7045177045177046}
- {id: 3, label: LEG_B, length: 0.23573534889427245, volume: 0.24125230202578268,
  height: 0.42721770982640545}
- {id: 4, label: LOWBODY, length: 0.07557777118123483, volume: 0.12538367096378147,
  height: 0.6098901098901099}
- {id: 5, label: HEAD_UPARM, length: 0.08841300310651863, volume: 0.16858502148557397,
  height: 0.8184778184778184}
- {id: 6, label: ARM_A, length: 0.10340250437881507, volume: 0.0906230816451811, height: 0.6591478696741854}
- {id: 7, label: LEG_A, length: 0.26722866544871215, volume: 0.2530693677102517, height: 0.24431543299467826}
edges:
- [0, 1]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 6]
- [4, 7]
