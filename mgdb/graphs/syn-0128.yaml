id: syn-0128
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1784370584446978, volume: 0.10081352687828998, height: 0.8127192982456141}
- {id: 1, label: LEG_B, length: 0.24335542830976226, volume: 0.23815600574254261,
  height: 0.21260387811634343}
- {id: 2, label: BODY, length: 0.08584591811784817, volume: 0.21024086776200346, height: 0.5402476780185758}
- {id: 3, label: HEAD, length: 0.07463028700660615, volume: 0.10847025043866644, height: 0.7622807017543859}
- {id: 4, label: LEG_A, length: 0.239294249676388, volume: 0.2426224278194289, height: 0.2202380952380952}
- {id: 5, label: ARM_A, length: 0.1784370584446978, volume: 0.09969692135906842, height: 0.8127192982456141}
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
