id: syn-0360
topology: BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+kick_r+hand_on_belly_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: kick_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.31197965167418457, volume: 0.27843564973511997,
  height: 0.8992361927144537}
- {id: 1, label: LEG_B, length: 0.28173122313493026, volume: 0.24322218759738237,
  height: 0.3974358974358976}
- {id: 2, label: BODY_ARM, length: 0.10491465840630085, volume: 0.23870364599563726,
  height: 0.6756756756756757}
- {id: 3, label: LEG_A, length: 0.30137446678458424, volume: 0.2396385166718604, height: 0.2652761457109282}
edges:
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
