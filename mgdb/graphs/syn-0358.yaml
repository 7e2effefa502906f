id: syn-0358
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l+hand_on_belly_l+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_A, length: 0.21853438620667345, volume: 0.10352422907488985,
  height: 0.771404109589041}
- {id: 1, label: LEG_B, length: 0.3056486965653535, volume: 0.2619572057898049, height: 0.26900933095096274}
- {id: 2, label: BODY_ARM, length: 0.09993998543234078, volume: 0.23678414096916298,
  height: 0.6912100456621005}
- {id: 3, label: HEAD_UPARM, length: 0.09891868110018662, volume: 0.16268093140339837,
  height: 0.8972602739726028}
- {id: 4, label: LEG_A, length: 0.2769582506954457, volume: 0.23505349276274387, height: 0.44661883018047405}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
