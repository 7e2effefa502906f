id: syn-0353
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l+upper_arm_on_body_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: LOWBODY, length: 0.08499756399341048, volume: 0.18536811236301895,
  height: 0.6388888888888888}
- {id: 1, label: ARM_B, length: 0.19113444864928253, volume: 0.10001543448062972,
  height: 0.7899305555555556}
- {id: 2, label: LEG_B, length: 0.2494448221455821, volume: 0.2146936255594999, height: 0.26422764227642276}
- {id: 3, label: BODY, length: 0.01963423318374384, volume: 0.014817101404537734,
  height: 0.7569444444444444}
- {id: 4, label: HEAD_UPARM, length: 0.08707887815873178, volume: 0.1532643926531872,
  height: 0.888888888888889}
- {id: 5, label: LEG_A, length: 0.2613530285415951, volume: 0.2437104491433863, height: 0.25966183574879215}
- {id: 6, label: ARM_A, length: 0.10635702532765415, volume: 0.08813088439574007,
  height: 0.7039473684210527}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 3]
- [1, 4]
- [2, 5]
- [3, 4]
- [3, 6]
