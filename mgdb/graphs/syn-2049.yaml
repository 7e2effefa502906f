id: syn-2049
topology: ARM+BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat+hand_on_belly_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
  left_arm_pose: hand_on_belly_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.14415259426179758, volume: 0.10573718814734756,
  height: 0.6333045729076792}
- {id: 1, label: LEG_B, length: 0.3176442104806344, volume: 0.27542105737188144, height: 0.2530987604958017}
- {id: 2, label: BODY_ARM, length: 0.07843448176316968, volume: 0.11996757633072143,
  height: 0.5901639344262295}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.1473266524490951, volume: 0.24002521840943888,
  height: 0.838407494145199}
- {id: 4, label: LEG_A, length: 0.3124420610453033, volume: 0.2588489597406107, height: 0.2474629195940672}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
