id: syn-0335
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2629494332289213, volume: 0.22093387652773425,
  height: 0.7604497354497354}
- {id: 1, label: BODY, length: 0.0994989952334271, volume: 0.2264180507677844, height: 0.5842086834733894}
- {id: 2, label: LEG_B, length: 0.23283947735664542, volume: 0.2387966154810404, height: 0.3495115995115996}
- {id: 3, label: ARM_A, length: 0.15812979512641356, volume: 0.08539642745220934,
  height: 0.8508470695970696}
- {id: 4, label: LEG_A, length: 0.24658229905459272, volume: 0.22845502977123158,
  height: 0.22777777777777775}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
