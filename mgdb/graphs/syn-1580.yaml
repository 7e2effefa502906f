id: syn-1580
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.26653487766105993, volume: 0.24986814345991562,
  height: 0.4687304565353346}
- {id: 1, label: HEAD_UPARM, length: 0.11261102992556123, volume: 0.1652162447257384,
  height: 0.8971845148315737}
- {id: 2, label: LEG_A, length: 0.3271926574853626, volume: 0.24841772151898733, height: 0.26018099547511314}
- {id: 3, label: BODY_ARM, length: 0.11897624123447903, volume: 0.23720991561181434,
  height: 0.6799899446958271}
- {id: 4, label: ARM_A, length: 0.1746851936935372, volume: 0.09928797468354429, height: 0.7129629629629629}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
