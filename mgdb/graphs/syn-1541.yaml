id: syn-1541
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l+arms_raised+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
  left_arm_pose: arms_raised
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.1815737778740329, volume: 0.10004072213926972, height: 0.6734550561797753}
- {id: 1, label: LEG_B, length: 0.26040604810228735, volume: 0.26347224107506445,
  height: 0.2280237937871778}
- {id: 2, label: BODY, length: 0.07869013441684247, volume: 0.19207275688882855, height: 0.5961665565102446}
- {id: 3, label: LEG_A, length: 0.21496376588922028, volume: 0.24270395004750916,
  height: 0.4107974787613045}
- {id: 4, label: HEAD, length: 0.08257008026517093, volume: 0.10859237138591014, height: 0.7914325842696629}
- {id: 5, label: ARM_A, length: 0.18179619345244602, volume: 0.09311795846341794,
  height: 0.8336353751359188}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
