id: syn-2463
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.21691581320107883, volume: 0.19767021199623763,
  height: 0.21336654213366543}
- {id: 1, label: LOWARM_A, length: 0.08882860026170507, volume: 0.07401779900151943,
  height: 0.46996838777660693}
- {id: 2, label: HEAD_UPARM, length: 0.10360644860929505, volume: 0.15939512336299835,
  height: 0.7120243531202434}
- {id: 3, label: LEG_A, length: 0.01736981534573624, volume: 0.015483684248607191,
  height: 0.4124809741248097}
- {id: 4, label: BODY_ARM, length: 0.0929033369542572, volume: 0.15165328123869473,
  height: 0.5136986301369862}
- {id: 5, label: ARM_A, length: 0.22171722613808273, volume: 0.09362564213877433,
  height: 0.8260559360730594}
- {id: 6, label: LEG_A, length: 0.2586587594898449, volume: 0.30815425801316837, height: 0.231915404950733}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
