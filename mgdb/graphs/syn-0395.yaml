id: syn-0395
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l+head_on_shoulder_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.1793426172935707, volume: 0.0987825550932347, height: 0.9310344827586208}
- {id: 1, label: LEG_B, length: 0.2467414384573924, volume: 0.21390044691015564, height: 0.2797704447632712}
- {id: 2, label: BODY, length: 0.09961741825088444, volume: 0.22961935583294807, height: 0.698529411764706}
- {id: 3, label: HEAD_UPARM, length: 0.21577793754547572, volume: 0.21343812605948528,
  height: 0.9590620031796503}
- {id: 4, label: LEG_A, length: 0.25852058845267667, volume: 0.24425951610417632,
  height: 0.274936061381074}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
