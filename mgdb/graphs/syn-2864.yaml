id: syn-2864
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together+reach_side_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
  left_arm_pose: reach_side_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.22814690336335702, volume: 0.0937724428029137, height: 0.5935645110902842}
- {id: 1, label: BODY_LEGS, length: 0.4271894971759957, volume: 0.710577613624705,
  height: 0.31092185865829963}
- {id: 2, label: UNLABELED, length: 0.020303334281029903, volume: 0.008515440648404636,
  height: 0.6752577319587629}
- {id: 3, label: HEAD, length: 0.10127012974671895, volume: 0.0997229916897507, height: 0.7628865979381445}
- {id: 4, label: ARM_A, length: 0.22309013543289827, volume: 0.08741151123422591,
  height: 0.8359887535145266}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
