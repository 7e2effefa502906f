id: syn-0792
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_r+hand_on_belly_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.22367872603123862, volume: 0.10887465690759378,
  height: 0.8338235294117646}
- {id: 1, label: LEG_B, length: 0.27381548268004363, volume: 0.25114364135407136,
  height: 0.41595528455284553}
- {id: 2, label: LOWARM_A, length: 0.0922019193206631, volume: 0.19853613906678866,
  height: 0.6244444444444444}
- {id: 3, label: HEAD_UPARM, length: 0.10456921190327441, volume: 0.1806953339432754,
  height: 0.8125}
- {id: 4, label: LEG_A, length: 0.3057346600647803, volume: 0.2607502287282708, height: 0.24024822695035447}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
