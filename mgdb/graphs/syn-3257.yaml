id: syn-3257
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.020848793626368323, volume: 0.000599970001499925,
  height: 0.9614457831325304}
- {id: 1, label: ARM_B, length: 0.1870298628148841, volume: 0.09412029398530074, height: 0.8939759036144578}
- {id: 2, label: UNLABELED, length: 0.015119463653011256, volume: 0.0002999850007499625,
  height: 0.9728915662650602}
- {id: 3, label: LEG_B, length: 0.24887033921635934, volume: 0.24733763311834409,
  height: 0.2673334848829279}
- {id: 4, label: BODY, length: 0.03698084077866203, volume: 0.06419679016049197, height: 0.7525100401606425}
- {id: 5, label: LOWBODY, length: 0.05380316366330194, volume: 0.11339433028348583,
  height: 0.6331994645247657}
- {id: 6, label: HEAD_UPARM, length: 0.08595667617549821, volume: 0.16041697915104244,
  height: 0.9029803424223208}
- {id: 7, label: LEG_A, length: 0.24887033921635934, volume: 0.23773811309434528,
  height: 0.26710616049102065}
- {id: 8, label: ARM_A, length: 0.10252052085555549, volume: 0.08189590520473976,
  height: 0.7100401606425703}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 7]
- [5, 8]
