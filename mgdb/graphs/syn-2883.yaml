id: syn-2883
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.1811455141522005, volume: 0.09720895680781068, height: 0.8519704433497537}
- {id: 1, label: LEG_B, length: 0.2505896922288154, volume: 0.24599384484771303, height: 0.4322165158555472}
- {id: 2, label: BODY, length: 0.08655299447983046, volume: 0.1616258091902791, height: 0.6498443486590039}
- {id: 3, label: HEAD_UPARM, length: 0.08621011181495478, volume: 0.1602462060914783,
  height: 0.8500676132521975}
- {id: 4, label: ARM_A, length: 0.11441745161004652, volume: 0.08574763875623476,
  height: 0.6869252873563216}
- {id: 5, label: LEG_A, length: 0.2810842357141525, volume: 0.24917754430648414, height: 0.25511458107424273}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
