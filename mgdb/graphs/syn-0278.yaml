id: syn-0278
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r+walk_l+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
  left_arm_pose: walk_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.27910568291741783, volume: 0.23953736113224774,
  height: 0.44748858447488593}
- {id: 1, label: BODY_ARM, length: 0.09540028262618037, volume: 0.2422766702176229,
  height: 0.6917808219178082}
- {id: 2, label: LEG_A, length: 0.31562700353645107, volume: 0.27225688631867295,
  height: 0.27572136403380937}
- {id: 3, label: HEAD_UPARM, length: 0.09592902942576408, volume: 0.15340130878100747,
  height: 0.8972602739726028}
- {id: 4, label: ARM_A, length: 0.21393800149418657, volume: 0.09252777355044894,
  height: 0.6815068493150684}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
