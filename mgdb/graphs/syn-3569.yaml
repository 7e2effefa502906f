id: syn-3569
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r+arm_raised_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
  left_arm_pose: arm_raised_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.09813277771835457, volume: 0.09427286356821589,
  height: 0.7243008314436885}
- {id: 1, label: UNLABELED, length: 0.02915876542660252, volume: 0.0031784107946026987,
  height: 0.8010204081632654}
- {id: 2, label: HEAD_UPARM, length: 0.16915413781681002, volume: 0.14302848575712143,
  height: 0.8056222488995598}
- {id: 3, label: LEG_B, length: 0.21627415681776696, volume: 0.24035982008995502,
  height: 0.33697199810156614}
- {id: 4, label: LOWBODY, length: 0.06945265017491743, volume: 0.17067466266866568,
  height: 0.561624649859944}
- {id: 5, label: BODY, length: 0.014701390260728673, volume: 0.01505247376311844,
  height: 0.663265306122449}
- {id: 6, label: LEG_A, length: 0.22846544015868733, volume: 0.2410794602698651, height: 0.22569027611044418}
- {id: 7, label: ARM_A, length: 0.17466068162613252, volume: 0.09235382308845579,
  height: 0.845578231292517}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
