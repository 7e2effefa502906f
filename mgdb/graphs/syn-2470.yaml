id: syn-2470
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+t_pose+arm_on_body_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.03143134108362892, volume: 0.0014641288433382138,
  height: 0.9588744588744588}
- {id: 1, label: ARM_A, length: 0.19600735463981278, volume: 0.10796023734299146,
  height: 0.8926127635805056}
- {id: 2, label: UNLABELED, length: 0.024655824223021632, volume: 0.0008476535408800185,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.27492776954963466, volume: 0.25206133929259456,
  height: 0.2683982683982684}
- {id: 4, label: BODY_ARM, length: 0.08187161613348198, volume: 0.19156970023888417,
  height: 0.6629148629148629}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.1161783248207852, volume: 0.21453340525545195,
  height: 0.8887445887445886}
- {id: 6, label: LEG_A, length: 0.27492776954963466, volume: 0.2315635354858596, height: 0.2683982683982684}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
