id: syn-1251
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_A, length: 0.1827025944021303, volume: 0.10623858000522059, height: 0.7123287671232875}
- {id: 1, label: LEG_B, length: 0.23253156169502764, volume: 0.2222222222222222, height: 0.2671232876712329}
- {id: 2, label: BODY, length: 0.0859801850255245, volume: 0.21091098929783347, height: 0.6446414182111201}
- {id: 3, label: HEAD_UPARM, length: 0.26182239569697835, volume: 0.22987905681719306,
  height: 0.8941469489414695}
- {id: 4, label: LEG_A, length: 0.23696326318033922, volume: 0.23074915165753065,
  height: 0.2547292889758643}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
