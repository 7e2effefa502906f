id: syn-2365
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_r+arm_raised_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_raised_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.2100665894432811, volume: 0.10795410795410795, height: 0.7837810337810337}
- {id: 1, label: LOWBODY, length: 0.07379359259758189, volume: 0.16254716254716256,
  height: 0.571916971916972}
- {id: 2, label: LEG_B, length: 0.21244323375749027, volume: 0.2356972356972357, height: 0.401098901098901}
- {id: 3, label: BODY, length: 0.021713525085723884, volume: 0.032571032571032575,
  height: 0.6749084249084248}
- {id: 4, label: LEG_A, length: 0.24339902485236514, volume: 0.2537922537922538, height: 0.23695054945054944}
- {id: 5, label: HEAD, length: 0.08290838796927846, volume: 0.1255871255871256, height: 0.7747252747252746}
- {id: 6, label: ARM_A, length: 0.1556756462942793, volume: 0.08185108185108185, height: 0.8461538461538461}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
