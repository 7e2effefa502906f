id: syn-2030
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.14537024562127385, volume: 0.10512542862299225,
  height: 0.6333045729076792}
- {id: 1, label: LEG_B, length: 0.32032733877743824, volume: 0.2757624977440895, height: 0.2530987604958017}
- {id: 2, label: BODY_ARM, length: 0.07909701478130801, volume: 0.12786500631654937,
  height: 0.5901639344262295}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.14012415383190768, volume: 0.2326294892618661,
  height: 0.844262295081967}
- {id: 4, label: LEG_A, length: 0.31508124698807205, volume: 0.2586175780545028, height: 0.2474629195940672}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
