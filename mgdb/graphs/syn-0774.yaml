id: syn-0774
topology: BODY_ARM+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r+arm_on_body_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.3316959103203495, volume: 0.29237668161434976,
  height: 0.8887943262411349}
- {id: 1, label: LEG_B, length: 0.2715600062560143, volume: 0.2456278026905829, height: 0.39684210526315794}
- {id: 2, label: BODY_ARM, length: 0.09445317688096304, volume: 0.21872197309417038,
  height: 0.66}
- {id: 3, label: LEG_A, length: 0.30229090654267315, volume: 0.24327354260089684,
  height: 0.25617021276595736}
edges:
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
