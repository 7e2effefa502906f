id: syn-2901
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r+hands_on_head+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
  left_arm_pose: hands_on_head
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.1702278279366628, volume: 0.10271115745568302, height: 0.6894117647058823}
- {id: 1, label: LEG_B, length: 0.23182346498101156, volume: 0.2489051094890511, height: 0.3959893048128342}
- {id: 2, label: BODY, length: 0.07289495053515684, volume: 0.1860271115745568, height: 0.6595155709342562}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.2659516615554697, volume: 0.20959332638164757,
  height: 0.8932126696832579}
- {id: 4, label: LEG_A, length: 0.259102094991699, volume: 0.25276329509906154, height: 0.26104328523862375}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
