id: syn-2043
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+t_pose+hand_on_belly_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: t_pose
  left_arm_pose: hand_on_belly_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_A, length: 0.21125477009724572, volume: 0.11589054248679788,
  height: 0.8414820473644005}
- {id: 1, label: LEG_B, length: 0.29636116981417443, volume: 0.26077772443590974,
  height: 0.26785714285714285}
- {id: 2, label: BODY_ARM, length: 0.08597044623173307, volume: 0.19107057129140662,
  height: 0.6688311688311689}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.1105377982738907, volume: 0.19606337013922226,
  height: 0.8831168831168832}
- {id: 4, label: LEG_A, length: 0.295875815582956, volume: 0.23619779164666344, height: 0.26785714285714285}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
