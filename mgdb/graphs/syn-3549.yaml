id: syn-3549
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.09750451963739953, volume: 0.0927599084447657, height: 0.717171717171717}
- {id: 1, label: UNLABELED, length: 0.028858936906582845, volume: 0.0031923864594627155,
  height: 0.7929292929292929}
- {id: 2, label: HEAD_UPARM, length: 0.16801010671069624, volume: 0.14383809179616913,
  height: 0.7898428731762066}
- {id: 3, label: LEG_B, length: 0.21405029173265555, volume: 0.24141669678352004,
  height: 0.3335682405449847}
- {id: 4, label: BODY, length: 0.06986310928078246, volume: 0.16823274304300687, height: 0.556149732620321}
- {id: 5, label: LEG_A, length: 0.22611621673320143, volume: 0.24213950126490788,
  height: 0.22341057635175282}
- {id: 6, label: ARM_A, length: 0.19559681899868203, volume: 0.1084206722081677, height: 0.827190827190827}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
