id: syn-1463
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: LEG_B, length: 0.3138131711802499, volume: 0.2551264980026631, height: 0.26018099547511314}
- {id: 1, label: HEAD_UPARM, length: 0.10800616579360531, volume: 0.1633821571238349,
  height: 0.8971845148315737}
- {id: 2, label: BODY_ARM, length: 0.1057271867088199, volume: 0.24087882822902792,
  height: 0.6799899446958271}
- {id: 3, label: LEG_A, length: 0.2590510533612776, volume: 0.23968042609853527, height: 0.4687304565353346}
- {id: 4, label: ARM_A, length: 0.21340242295604733, volume: 0.10093209054593874,
  height: 0.8294369029663147}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
