id: syn-0676
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+t_pose+arms_forward+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: t_pose
  left_arm_pose: arms_forward
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18011143066332683, volume: 0.1013903017972194, height: 0.9217171717171717}
- {id: 1, label: LEG_B, length: 0.24680008238186404, volume: 0.24844580083644174,
  height: 0.2798463356973994}
- {id: 2, label: BODY, length: 0.07210005802557365, volume: 0.18989487962021026, height: 0.6883680555555556}
- {id: 3, label: HEAD, length: 0.10620949917293987, volume: 0.12444896575110208, height: 0.9358465608465611}
- {id: 4, label: LEG_A, length: 0.2503209581549299, volume: 0.237594664858144, height: 0.2795508274231677}
- {id: 5, label: ARM_A, length: 0.14445797160136561, volume: 0.09822538713688257,
  height: 0.8626543209876543}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
