id: syn-2462
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.24828837111267113, volume: 0.2117266414141414, height: 0.402046783625731}
- {id: 1, label: BODY_ARM, length: 0.10695700591206168, volume: 0.19696969696969696,
  height: 0.5833333333333334}
- {id: 2, label: HEAD_UPARM, length: 0.11174349413802638, volume: 0.1753472222222222,
  height: 0.7555555555555554}
- {id: 3, label: ARM_A, length: 0.22605752026655682, volume: 0.11126893939393939,
  height: 0.8333333333333331}
- {id: 4, label: LEG_A, length: 0.306953608570684, volume: 0.3046875, height: 0.24955555555555559}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
