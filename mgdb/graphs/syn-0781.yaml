id: syn-0781
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.20609623789600534, volume: 0.10683327704604302,
  height: 0.8337009803921567}
- {id: 1, label: LEG_B, length: 0.2492712163179941, volume: 0.24743892828999214, height: 0.41595528455284553}
- {id: 2, label: BODY, length: 0.016408728580195275, volume: 0.02183946864797929,
  height: 0.6902777777777778}
- {id: 3, label: LOWBODY, length: 0.0630254638493436, volume: 0.11516379601485988,
  height: 0.6055555555555554}
- {id: 4, label: HEAD_UPARM, length: 0.1009146101884453, volume: 0.16976246763480807,
  height: 0.8122549019607842}
- {id: 5, label: ARM_A, length: 0.08595452000290615, volume: 0.08161657097827313,
  height: 0.6616666666666666}
- {id: 6, label: LEG_A, length: 0.27832922316511016, volume: 0.2573454913880446, height: 0.24024822695035447}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
