id: syn-2512
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r+hands_on_head+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
  left_arm_pose: hands_on_head
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.10052057450087087, volume: 0.08457374830852503,
  height: 0.7036485480268055}
- {id: 1, label: LOWBODY, length: 0.07814147844748405, volume: 0.13599458728010827,
  height: 0.6512959614225436}
- {id: 2, label: BODY, length: 0.016736323247973243, volume: 0.013531799729364007,
  height: 0.7496483825597747}
- {id: 3, label: HEAD_UPARM, length: 0.29185575975888073, volume: 0.2864230942715381,
  height: 0.9008438818565401}
- {id: 4, label: LEG_B, length: 0.2618705628489768, volume: 0.24124191850849497, height: 0.3991360257183042}
- {id: 5, label: LEG_A, length: 0.25087530119581425, volume: 0.23823485190196964,
  height: 0.2667205314660202}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
