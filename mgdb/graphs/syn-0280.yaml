id: syn-0280
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r+walk_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
  left_arm_pose: walk_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.26052528125067304, volume: 0.22265564050553907,
  height: 0.9015015015015015}
- {id: 1, label: LEG_B, length: 0.2340262012742549, volume: 0.24340770791075048, height: 0.39685839685839697}
- {id: 2, label: BODY, length: 0.08251790396866111, volume: 0.20720861288812606, height: 0.6692004504504504}
- {id: 3, label: ARM_A, length: 0.1781200898010853, volume: 0.0920580433765018, height: 0.6722972972972973}
- {id: 4, label: LEG_A, length: 0.24481052370532563, volume: 0.23466999531908253,
  height: 0.25865865865865856}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
