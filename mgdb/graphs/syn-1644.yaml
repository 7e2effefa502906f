id: syn-1644
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2856070247216038, volume: 0.24849751763783642, height: 0.4687304565353346}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.13145286900085956, volume: 0.21635746015155477,
  height: 0.8782051282051282}
- {id: 2, label: LEG_A, length: 0.3506052274854002, volume: 0.2448392997125686, height: 0.26018099547511314}
- {id: 3, label: BODY_ARM, length: 0.10276943714716281, volume: 0.18513195714659003,
  height: 0.6666666666666665}
- {id: 4, label: ARM_A, length: 0.12956544164497347, volume: 0.10517376535145023,
  height: 0.7115384615384616}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
