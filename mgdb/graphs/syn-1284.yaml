id: syn-1284
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.2304595768203811, volume: 0.21080754977161073, height: 0.42655935613682106}
- {id: 1, label: BODY, length: 0.09084238356199907, volume: 0.1777126605188313, height: 0.7112676056338029}
- {id: 2, label: ARM_A, length: 0.1636884750444807, volume: 0.13229337240368869, height: 0.715962441314554}
- {id: 3, label: LEG_A, length: 0.26306057954340917, volume: 0.2639834525553736, height: 0.290263319044703}
- {id: 4, label: HEAD_UPARM, length: 0.2519489850297299, volume: 0.21520296475049552,
  height: 0.9590268886043535}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
