id: syn-1247
topology: ARM+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat+hand_on_belly_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
  left_arm_pose: hand_on_belly_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.12036174367085897, volume: 0.10912647784298717,
  height: 0.6323586744639375}
- {id: 1, label: LEG_B, length: 0.32523554028292523, volume: 0.2776218423067109, height: 0.247036510194405}
- {id: 2, label: LOWARM_A, length: 0.06640720664357551, volume: 0.07918686739814579,
  height: 0.5713450292397662}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.16465837341638287, volume: 0.26511865271753,
  height: 0.8330409356725145}
- {id: 4, label: LEG_A, length: 0.3233371359862574, volume: 0.26894615973462616, height: 0.24608819345661456}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
