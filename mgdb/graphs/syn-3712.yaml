id: syn-3712
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.15787744254256209, volume: 0.1136417415996214, height: 0.6532467532467531}
- {id: 1, label: LEG_B, length: 0.24567490059775027, volume: 0.24355182205395173,
  height: 0.24992784992784992}
- {id: 2, label: BODY, length: 0.07252508535750214, volume: 0.16392569805963086, height: 0.6047077922077921}
- {id: 3, label: HEAD_UPARM, length: 0.28819861208755576, volume: 0.24372929484145764,
  height: 0.875901875901876}
- {id: 4, label: LEG_A, length: 0.23572395941462973, volume: 0.23515144344533837,
  height: 0.26920995670995673}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
