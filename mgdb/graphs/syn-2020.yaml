id: syn-2020
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.08135004542197845, volume: 0.09360136408507581,
  height: 0.4904970760233917}
- {id: 1, label: BODY, length: 0.027346930058790027, volume: 0.03670465763259445,
  height: 0.5771929824561403}
- {id: 2, label: HEAD_UPARM, length: 0.08562795573996035, volume: 0.13874181100242303,
  height: 0.6907894736842105}
- {id: 3, label: LOWBODY, length: 0.06774459435598498, volume: 0.12088306560172304,
  height: 0.4608636977058029}
- {id: 4, label: LEG_B, length: 0.25287194590251577, volume: 0.25962487660414607,
  height: 0.20065789473684215}
- {id: 5, label: ARM_A, length: 0.19273571155620756, volume: 0.07978102844835322,
  height: 0.7960526315789475}
- {id: 6, label: LEG_A, length: 0.2618492491182549, volume: 0.2699452571120883, height: 0.20165238678090577}
- {id: 7, label: UNLABELED, length: 0.030473567846307902, volume: 0.0007179395135959795,
  height: 0.9921052631578948}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 7]
