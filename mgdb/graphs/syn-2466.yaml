id: syn-2466
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.22603394540960972, volume: 0.11676371437327614,
  height: 0.8463317911434236}
- {id: 1, label: LEG_B, length: 0.2885374105621339, volume: 0.24578608642353664, height: 0.2281456689776077}
- {id: 2, label: BODY_ARM, length: 0.10030590458129501, volume: 0.22678516702421087,
  height: 0.5725930821766909}
- {id: 3, label: HEAD_UPARM, length: 0.1053238600333699, volume: 0.18487588109102054,
  height: 0.7584269662921348}
- {id: 4, label: LEG_A, length: 0.2797988794135915, volume: 0.22578915108795589, height: 0.23604215660656727}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
