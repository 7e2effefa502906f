id: syn-1643
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l+upper_arm_on_body_l+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.19056016068953008, volume: 0.09661082976236852,
  height: 0.7682959401709402}
- {id: 1, label: BODY, length: 0.015961723672001098, volume: 0.011297234125438255,
  height: 0.7720797720797721}
- {id: 2, label: LEG_B, length: 0.28348860978908486, volume: 0.2795740812881444, height: 0.26651873767258377}
- {id: 3, label: LOWBODY, length: 0.07299298656855005, volume: 0.1382937280872614,
  height: 0.6730769230769231}
- {id: 4, label: HEAD_UPARM, length: 0.09475929711683743, volume: 0.14712375016231657,
  height: 0.8971845148315737}
- {id: 5, label: LEG_A, length: 0.23061002358172827, volume: 0.2413972211401117, height: 0.4677843523997369}
- {id: 6, label: ARM_A, length: 0.11162719858226829, volume: 0.08570315543435918,
  height: 0.7070512820512822}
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
