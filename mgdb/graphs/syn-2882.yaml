id: syn-2882
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l+upper_arm_on_body_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.18115189921134242, volume: 0.09177247857953959,
  height: 0.8537456445993029}
- {id: 1, label: BODY, length: 0.06931546936836988, volume: 0.11706410653453082, height: 0.6839430894308943}
- {id: 2, label: LEG_A, length: 0.2829007393015255, volume: 0.29111179931867454, height: 0.2822616407982261}
- {id: 3, label: HEAD_UPARM, length: 0.09062821438274538, volume: 0.16124703210488284,
  height: 0.8958333333333335}
- {id: 4, label: LEG_A, length: 0.023369643776445077, volume: 0.040673066997006305,
  height: 0.5999999999999999}
- {id: 5, label: ARM_A, length: 0.10878804661945767, volume: 0.08640445958501085,
  height: 0.7245426829268291}
- {id: 6, label: LOWBODY, length: 0.03731389020135002, volume: 0.0403633735934758,
  height: 0.6219512195121951}
- {id: 7, label: LEG_B, length: 0.20653209713876416, volume: 0.17136368328687931,
  height: 0.4446757882212969}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
