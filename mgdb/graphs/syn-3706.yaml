id: syn-3706
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+legs_together+hand_on_belly_l+head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: legs_together
  left_arm_pose: hand_on_belly_l
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_A, length: 0.3157043100712815, volume: 0.11861493123772102, height: 0.7827781715095676}
- {id: 1, label: BODY_LEGS, length: 0.525426158733742, volume: 0.6924729862475442,
  height: 0.3631918980268902}
- {id: 2, label: HEAD_UPARM, length: 0.1588695311949766, volume: 0.18891208251473474,
  height: 0.8855421686746987}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
