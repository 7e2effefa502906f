id: syn-3675
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.19732025628157998, volume: 0.09939148073022312,
  height: 0.8388252977222801}
- {id: 1, label: HEAD_UPARM, length: 0.10886648160202497, volume: 0.1607351404511648,
  height: 0.7791716447630427}
- {id: 2, label: LEG_B, length: 0.3092731177439487, volume: 0.2451902391050464, height: 0.21807576077025786}
- {id: 3, label: BODY_ARM, length: 0.10723500955862496, volume: 0.2542258282623394,
  height: 0.5804565176381814}
- {id: 4, label: LEG_A, length: 0.2773051348138215, volume: 0.24045731145122626, height: 0.23735563520509761}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
