id: syn-0694
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11307266801904885, volume: 0.10768751945222532,
  height: 0.6460268317853457}
- {id: 1, label: LEG_B, length: 0.2521627959980024, volume: 0.2583255524431995, height: 0.2534113060428851}
- {id: 2, label: LOWBODY, length: 0.07759708104763798, volume: 0.1330013486876232,
  height: 0.5789473684210527}
- {id: 3, label: BODY, length: 0.0240379562832572, volume: 0.014731818653387282, height: 0.7119883040935673}
- {id: 4, label: LEG_A, length: 0.2632681690328394, volume: 0.26133416329494763, height: 0.26315789473684215}
- {id: 5, label: HEAD, length: 0.09382268724319504, volume: 0.13642494034650898, height: 0.8764132553606239}
- {id: 6, label: ARM_A, length: 0.17603864237601918, volume: 0.0884946571221081, height: 0.6381286549707601}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
