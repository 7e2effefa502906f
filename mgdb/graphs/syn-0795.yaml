id: syn-0795
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+legs_together+hand_on_belly_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: legs_together
  left_arm_pose: hand_on_belly_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.29795033191369397, volume: 0.1043692032629344, height: 0.8236853733981441}
- {id: 1, label: BODY_LEGS, length: 0.5485089289550953, volume: 0.7099117219801094,
  height: 0.3773972602739726}
- {id: 2, label: HEAD_UPARM, length: 0.15354073913121094, volume: 0.18571907475695607,
  height: 0.8904109589041096}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
