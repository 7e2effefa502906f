id: syn-0363
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_A, length: 0.16058058704719166, volume: 0.09194505151420543,
  height: 0.7323498419388831}
- {id: 1, label: LEG_B, length: 0.23900817485129353, volume: 0.2174523883858882, height: 0.2606080855329101}
- {id: 2, label: BODY, length: 0.09292092622202024, volume: 0.22338432719325632, height: 0.6446414182111201}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.2570721640651123, volume: 0.21979394317827036,
  height: 0.8900996264009963}
- {id: 4, label: LEG_A, length: 0.25041814781438226, volume: 0.24742428972837965,
  height: 0.25610482430017856}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
