id: syn-1469
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1765708159825028, volume: 0.0921595598349381, height: 0.6822194199243378}
- {id: 1, label: LEG_B, length: 0.26522350195374467, volume: 0.25372014505439544,
  height: 0.23408311094166978}
- {id: 2, label: LOWBODY, length: 0.07785443849677304, volume: 0.16556208578216833,
  height: 0.5737704918032787}
- {id: 3, label: BODY, length: 0.021096728830438203, volume: 0.01950731524321621,
  height: 0.7131147540983606}
- {id: 4, label: HEAD_UPARM, length: 0.09191892438373186, volume: 0.12854820557709143,
  height: 0.8688524590163935}
- {id: 5, label: LEG_A, length: 0.2611041094113569, volume: 0.2445917218957109, height: 0.23446435379336636}
- {id: 6, label: ARM_A, length: 0.1062314809414524, volume: 0.09591096661247968, height: 0.6293260473588344}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
