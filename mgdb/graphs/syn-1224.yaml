id: syn-1224
topology: ARM+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.1197859798910271, volume: 0.11248087060023804, height: 0.6323586744639375}
- {id: 1, label: LEG_B, length: 0.32367973992395865, volume: 0.27750382587995237,
  height: 0.247036510194405}
- {id: 2, label: LOWARM_A, length: 0.06608954038900762, volume: 0.07796293147423906,
  height: 0.5713450292397662}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.16865432294074284, volume: 0.26432579493283453,
  height: 0.8330409356725145}
- {id: 4, label: LEG_A, length: 0.32179041685526383, volume: 0.2677265771127359, height: 0.24608819345661456}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
