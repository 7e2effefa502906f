id: syn-2510
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_A, length: 0.16479694767804623, volume: 0.10077400567093263,
  height: 0.7729957805907172}
- {id: 1, label: BODY, length: 0.07280908910246457, volume: 0.15480113418652772, height: 0.658227848101266}
- {id: 2, label: UNLABELED, length: 0.013895828506087319, volume: 0.008429764732929725,
  height: 0.7594936708860759}
- {id: 3, label: HEAD_UPARM, length: 0.28511389789502734, volume: 0.24760518047359947,
  height: 0.8974931744849838}
- {id: 4, label: LEG_B, length: 0.2144513277855419, volume: 0.23511380182389452, height: 0.4620253164556961}
- {id: 5, label: LEG_A, length: 0.24893290903283266, volume: 0.25327611311211584,
  height: 0.27294303797468356}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
