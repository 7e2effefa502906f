id: syn-2498
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+t_pose+hands_on_head+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: t_pose
  left_arm_pose: hands_on_head
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_A, length: 0.18192689800224543, volume: 0.11377066347520383,
  height: 0.8234690386589122}
- {id: 1, label: LEG_B, length: 0.23958361482172336, volume: 0.2433241080110704, height: 0.2616033755274262}
- {id: 2, label: BODY, length: 0.06608512230169894, volume: 0.165981000822799, height: 0.6464135021097045}
- {id: 3, label: HEAD_UPARM, length: 0.2728207500526088, volume: 0.24549330540803352,
  height: 0.8886592611728233}
- {id: 4, label: LEG_A, length: 0.2395836148217233, volume: 0.23143092228289325, height: 0.2616033755274262}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
