id: syn-0796
topology: BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+kick_r+hand_on_belly_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: kick_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.330038012600729, volume: 0.2965470548408937,
  height: 0.8887943262411349}
- {id: 1, label: LEG_B, length: 0.27020268257156743, volume: 0.24328593996840442,
  height: 0.39684210526315794}
- {id: 2, label: BODY_ARM, length: 0.09897932256545067, volume: 0.2181223200180546,
  height: 0.66}
- {id: 3, label: LEG_A, length: 0.3007799822622529, volume: 0.24204468517264724, height: 0.25617021276595736}
edges:
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
