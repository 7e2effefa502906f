id: syn-1457
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.032631873831816115, volume: 0.0015904572564612327,
  height: 0.5666666666666665}
- {id: 1, label: ARM_A, length: 0.207125787696866, volume: 0.10019880715705766, height: 0.7337164750957855}
- {id: 2, label: LEG_B, length: 0.3028999643473934, volume: 0.25752153744201456, height: 0.26018099547511314}
- {id: 3, label: BODY_ARM, length: 0.10255019409486157, volume: 0.23671305500331344,
  height: 0.6799899446958271}
- {id: 4, label: LEG_A, length: 0.2505420504212438, volume: 0.2436050364479788, height: 0.4687304565353346}
- {id: 5, label: HEAD_UPARM, length: 0.10425012960781892, volume: 0.16037110669317428,
  height: 0.8971845148315737}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
