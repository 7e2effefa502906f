id: syn-2279
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1157488197716799, volume: 0.09432831347868434, height: 0.7136752136752136}
- {id: 1, label: LEG_B, length: 0.28678354254151245, volume: 0.23818086461377086,
  height: 0.4044566544566544}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.12350391694956667, volume: 0.24881995954147,
  height: 0.8717948717948717}
- {id: 3, label: BODY, length: 0.02856273231245678, volume: 0.010938787742563872,
  height: 0.7179487179487178}
- {id: 4, label: LOWBODY, length: 0.0591099808980031, volume: 0.08406383456956619,
  height: 0.6346153846153846}
- {id: 5, label: LEG_A, length: 0.280892534633293, volume: 0.2411028695587023, height: 0.2764423076923077}
- {id: 6, label: ARM_A, length: 0.10539847289348793, volume: 0.08256537049524236,
  height: 0.7058823529411765}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
