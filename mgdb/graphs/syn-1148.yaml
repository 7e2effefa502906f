id: syn-1148
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.15361859822026783, volume: 0.10589254766031196,
  height: 0.8336798336798337}
- {id: 1, label: LEG_B, length: 0.21119977637859388, volume: 0.21880415944540726,
  height: 0.4512802275960172}
- {id: 2, label: BODY, length: 0.016850309521430115, volume: 0.013258232235701908,
  height: 0.7207207207207207}
- {id: 3, label: LOWBODY, length: 0.0514212118796621, volume: 0.06906412478336223,
  height: 0.6418918918918919}
- {id: 4, label: HEAD_UPARM, length: 0.10324788945674221, volume: 0.17149046793760833,
  height: 0.8776671408250354}
- {id: 5, label: LEG_A, length: 0.2551402468709141, volume: 0.2668110918544194, height: 0.2846463484761356}
- {id: 6, label: LOWBODY, length: 0.058031669951632434, volume: 0.05797227036395147,
  height: 0.6743243243243242}
- {id: 7, label: ARM_A, length: 0.15049029772075723, volume: 0.09670710571923744,
  height: 0.6621621621621621}
edges:
- [0, 2]
- [0, 4]
- [0, 7]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 7]
