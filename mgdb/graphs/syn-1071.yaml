id: syn-1071
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.09631712475395965, volume: 0.10736754966887417,
  height: 0.6323586744639375}
- {id: 1, label: LEG_B, length: 0.2619333642198793, volume: 0.26498344370860927, height: 0.247036510194405}
- {id: 2, label: LOWBODY, length: 0.0509646759015644, volume: 0.0767384105960265,
  height: 0.5713450292397662}
- {id: 3, label: HEAD_UPARM, length: 0.1171092120314938, volume: 0.1668046357615894,
  height: 0.8508771929824562}
- {id: 4, label: LEG_A, length: 0.26092059034949494, volume: 0.26490066225165565,
  height: 0.24561403508771934}
- {id: 5, label: BODY, length: 0.015161808835049199, volume: 0.020281456953642384,
  height: 0.682261208576998}
- {id: 6, label: ARM_A, length: 0.19759322390855877, volume: 0.09892384105960264,
  height: 0.7953216374269007}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [5, 6]
