id: syn-0191
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: LEG_B, length: 0.2571932344089621, volume: 0.2357408555486671, height: 0.44661883018047405}
- {id: 1, label: ARM_B, length: 0.17819428761126557, volume: 0.0996590204587725, height: 0.7442922374429224}
- {id: 2, label: BODY, length: 0.020836333326869752, volume: 0.021233725976441416,
  height: 0.773972602739726}
- {id: 3, label: LOWBODY, length: 0.0721462415475519, volume: 0.14662120272783635,
  height: 0.67053038285915}
- {id: 4, label: HEAD_UPARM, length: 0.09203236954746181, volume: 0.15034097954122755,
  height: 0.8972602739726028}
- {id: 5, label: LEG_A, length: 0.2848550144644585, volume: 0.2554246745195289, height: 0.26900933095096274}
- {id: 6, label: ARM_A, length: 0.09474251909343043, volume: 0.09097954122752636,
  height: 0.7174657534246576}
edges:
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
