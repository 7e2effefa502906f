id: syn-3250
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.1413334747771355, volume: 0.09818103695216271, height: 0.6246642246642246}
- {id: 1, label: LEG_B, length: 0.31167438619614174, volume: 0.27069607562303066,
  height: 0.2451770451770452}
- {id: 2, label: BODY_ARM, length: 0.06341620381095914, volume: 0.099112002291607,
  height: 0.5692307692307692}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.15575756164765375, volume: 0.263391578344314,
  height: 0.8305462653288741}
- {id: 4, label: LEG_A, length: 0.3278183735681099, volume: 0.2686193067888857, height: 0.24452214452214444}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
