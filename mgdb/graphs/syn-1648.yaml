id: syn-1648
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l+hand_on_belly_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.2266451528983332, volume: 0.09440892395592436, height: 0.8290598290598291}
- {id: 1, label: LEG_B, length: 0.3085915663810704, volume: 0.26703849816351516, height: 0.26018099547511314}
- {id: 2, label: BODY_ARM, length: 0.09187003298286582, volume: 0.21439259964630666,
  height: 0.6730769230769231}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.11815260052791061, volume: 0.18473677050741397,
  height: 0.8846153846153845}
- {id: 4, label: LEG_A, length: 0.25474064720982, volume: 0.2394232077268399, height: 0.4687304565353346}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
