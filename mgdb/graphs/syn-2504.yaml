id: syn-2504
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r+hands_on_head+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
  left_arm_pose: hands_on_head
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.24749434025755532, volume: 0.23140186915887853,
  height: 0.389916693714162}
- {id: 1, label: ARM_A, length: 0.13337654203836097, volume: 0.1120747663551402, height: 0.698010849909584}
- {id: 2, label: BODY, length: 0.0722513686610095, volume: 0.142803738317757, height: 0.6648583484026522}
- {id: 3, label: HEAD_UPARM, length: 0.2916519762303147, volume: 0.25592523364485986,
  height: 0.900253164556962}
- {id: 4, label: LEG_A, length: 0.25522577281275954, volume: 0.2577943925233645, height: 0.27303094233473985}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
