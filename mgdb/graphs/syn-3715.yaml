id: syn-3715
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.19625592188964558, volume: 0.10750997702261457,
  height: 0.8793671720500988}
- {id: 1, label: LEG_B, length: 0.21966156400641898, volume: 0.24017414439472728,
  height: 0.275185577942736}
- {id: 2, label: BODY, length: 0.07499525356132689, volume: 0.1734792598863224, height: 0.6470588235294119}
- {id: 3, label: HEAD_UPARM, length: 0.27244241291873006, volume: 0.23950900955375498,
  height: 0.8957662218131612}
- {id: 4, label: LEG_A, length: 0.2366448476238785, volume: 0.2393276091425807, height: 0.2474892395982783}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
