id: syn-2058
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.19629446696473699, volume: 0.09976042165788213,
  height: 0.8762626262626265}
- {id: 1, label: LEG_B, length: 0.20949183031436408, volume: 0.23766171538092953,
  height: 0.2858252858252857}
- {id: 2, label: BODY, length: 0.07805036542695092, volume: 0.19664590321034978, height: 0.6496052966641203}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.25804122384385736, volume: 0.22462865356971728,
  height: 0.8944805194805194}
- {id: 4, label: LEG_A, length: 0.2581221134500907, volume: 0.24130330618112117, height: 0.25043750575665463}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
