id: syn-0773
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.1344468989069429, volume: 0.10403107285324376, height: 0.6470588235294118}
- {id: 1, label: LEG_B, length: 0.3081968200600197, volume: 0.2625446147386101, height: 0.2534113060428851}
- {id: 2, label: BODY_ARM, length: 0.09877842350436045, volume: 0.15809363846315347,
  height: 0.587719298245614}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.13690223474292493, volume: 0.21131639722863743,
  height: 0.8508771929824562}
- {id: 4, label: LEG_A, length: 0.3216756227857521, volume: 0.26401427671635525, height: 0.26315789473684215}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
