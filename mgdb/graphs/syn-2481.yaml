id: syn-2481
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together+upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.27743070974548784, volume: 0.11591116519622756,
  height: 0.8105423987776931}
- {id: 1, label: BODY_LEGS, length: 0.4213650413456781, volume: 0.6045025859446305,
  height: 0.3268765133171913}
- {id: 2, label: BODY, length: 0.031174287773604908, volume: 0.015059324612108307,
  height: 0.7272727272727272}
- {id: 3, label: HEAD_UPARM, length: 0.15351920531735325, volume: 0.19425007605719502,
  height: 0.8766233766233766}
- {id: 4, label: LOWARM_A, length: 0.11651075581787576, volume: 0.07027684818983876,
  height: 0.7012987012987014}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
