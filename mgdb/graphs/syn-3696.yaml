id: syn-3696
topology: ARM+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l+hand_on_belly_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.2368276468129107, volume: 0.10610446821900567, height: 0.8396830565505263}
- {id: 1, label: LOWARM_A, length: 0.08257388364669165, volume: 0.15940843297671495,
  height: 0.6752342704149932}
- {id: 2, label: LEG_B, length: 0.31252430703262923, volume: 0.28269351793580866,
  height: 0.2784723800863832}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.11764056481091634, volume: 0.21516677155443678,
  height: 0.8853413654618474}
- {id: 4, label: LEG_A, length: 0.2504335976968521, volume: 0.23662680931403401, height: 0.45754446356855993}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
