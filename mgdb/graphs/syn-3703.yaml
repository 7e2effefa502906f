id: syn-3703
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat+hand_on_belly_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
  left_arm_pose: hand_on_belly_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.12902458213614648, volume: 0.10607651038021926,
  height: 0.6334635416666666}
- {id: 1, label: LOWARM_A, length: 0.07860188330093808, volume: 0.1003615581992069,
  height: 0.578926282051282}
- {id: 2, label: LEG_B, length: 0.31093898882567167, volume: 0.2758339164917191, height: 0.2473323170731707}
- {id: 3, label: HEAD_UPARM, length: 0.15382119956101536, volume: 0.24988336832283647,
  height: 0.8435019841269842}
- {id: 4, label: LEG_A, length: 0.32761334617622845, volume: 0.2678446466060182, height: 0.24925595238095233}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
