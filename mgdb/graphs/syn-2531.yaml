id: syn-2531
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_r+head_on_shoulder_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.17953475950210793, volume: 0.12190636732817409,
  height: 0.8741269841269843}
- {id: 1, label: LEG_B, length: 0.23368290704440908, volume: 0.23630373151482645,
  height: 0.4866666666666666}
- {id: 2, label: BODY, length: 0.07871881481178176, volume: 0.15201900237529692, height: 0.693925925925926}
- {id: 3, label: HEAD_UPARM, length: 0.24032991897242173, volume: 0.23676346640104207,
  height: 0.9500529100529099}
- {id: 4, label: LEG_A, length: 0.2677335996692795, volume: 0.2530074323806605, height: 0.28750000000000003}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
