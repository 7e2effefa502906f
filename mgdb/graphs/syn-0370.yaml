id: syn-0370
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.1762685108513924, volume: 0.0893987341772152, height: 0.8658478979688239}
- {id: 1, label: LEG_B, length: 0.23386549438958906, volume: 0.21962025316455694,
  height: 0.2606080855329101}
- {id: 2, label: BODY, length: 0.0867983908585941, volume: 0.21566455696202533, height: 0.6378424657534246}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.25803764214629926, volume: 0.22452531645569623,
  height: 0.887062404870624}
- {id: 4, label: LEG_A, length: 0.24502996175412528, volume: 0.25079113924050633,
  height: 0.25610482430017856}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
