id: syn-1132
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r+walk_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
  left_arm_pose: walk_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.15043253131623288, volume: 0.10501553484243231,
  height: 0.8341995841995843}
- {id: 1, label: LEG_B, length: 0.21916585505046876, volume: 0.2227252552152685, height: 0.4512802275960172}
- {id: 2, label: BODY, length: 0.06908021531626339, volume: 0.1442521083000444, height: 0.668918918918919}
- {id: 3, label: UNLABELED, length: 0.016823651046287077, volume: 0.007456724367509986,
  height: 0.7717717717717718}
- {id: 4, label: LEG_A, length: 0.26068403511226895, volume: 0.2770528184642698, height: 0.2846463484761356}
- {id: 5, label: HEAD, length: 0.08974108562537444, volume: 0.1366178428761651, height: 0.8980855855855856}
- {id: 6, label: ARM_A, length: 0.14884955497656435, volume: 0.10297381269418553,
  height: 0.7012012012012011}
- {id: 7, label: UNLABELED, length: 0.02103808266241367, volume: 0.0007101642254771415,
  height: 0.5337837837837838}
- {id: 8, label: UNLABELED, length: 0.024184988894126472, volume: 0.003195739014647137,
  height: 0.5270270270270271}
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
- [6, 7]
- [6, 8]
- [7, 8]
