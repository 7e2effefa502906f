id: syn-3229
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.1093869177785315, volume: 0.08640023001725129, height: 0.6249084249084248}
- {id: 1, label: LEG_B, length: 0.24857017846888677, volume: 0.265382403680276, height: 0.24590964590964595}
- {id: 2, label: LOWBODY, length: 0.05572904901063141, volume: 0.10379528464634848,
  height: 0.576068376068376}
- {id: 3, label: HEAD_UPARM, length: 0.10123544742349262, volume: 0.16618746405980447,
  height: 0.8612685560053981}
- {id: 4, label: BODY, length: 0.021558066354887023, volume: 0.020270270270270268,
  height: 0.6871794871794871}
- {id: 5, label: LEG_A, length: 0.26147710597858226, volume: 0.2702702702702703, height: 0.24347319347319335}
- {id: 6, label: ARM_A, length: 0.2020432349849885, volume: 0.08769407705577918, height: 0.8297720797720798}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
