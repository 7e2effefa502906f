id: syn-2895
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat+hand_on_belly_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
  left_arm_pose: hand_on_belly_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.13757041938688, volume: 0.10140280561122245, height: 0.6539062499999999}
- {id: 1, label: LEG_B, length: 0.3208133585764499, volume: 0.2591182364729459, height: 0.24558423913043476}
- {id: 2, label: BODY_ARM, length: 0.095541571945962, volume: 0.1968937875751503,
  height: 0.609375}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.11255837648434473, volume: 0.19198396793587177,
  height: 0.8671875000000001}
- {id: 4, label: LEG_A, length: 0.33351627360636343, volume: 0.25060120240480965,
  height: 0.24456521739130432}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
