id: syn-1149
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.028395540112725354, volume: 0.0004896759977148454,
  height: 0.984375}
- {id: 1, label: UNLABELED, length: 0.014197770056362668, volume: 0.0009793519954296908,
  height: 0.96875}
- {id: 2, label: UNLABELED, length: 0.020579522067091842, volume: 0.0004896759977148454,
  height: 0.9765625}
- {id: 3, label: ARM_B, length: 0.17949726576229247, volume: 0.09516036888925161,
  height: 0.7686491935483872}
- {id: 4, label: LEG_A, length: 0.22495910800118915, volume: 0.2613237574471558, height: 0.21875000000000003}
- {id: 5, label: BODY, length: 0.013021582803609703, volume: 0.019260589243450584,
  height: 0.6076388888888888}
- {id: 6, label: LOWBODY, length: 0.04377055234842627, volume: 0.08887619358524443,
  height: 0.5088541666666666}
- {id: 7, label: HEAD_UPARM, length: 0.09970837907046703, volume: 0.1542479392801763,
  height: 0.7578125}
- {id: 8, label: LEG_A, length: 0.07836996247425951, volume: 0.16787725454990615,
  height: 0.3741319444444444}
- {id: 9, label: ARM_A, length: 0.15178098348302121, volume: 0.12747898473843142,
  height: 0.5032552083333333}
- {id: 10, label: LEG_B, length: 0.14571933382055494, volume: 0.08381620827552436,
  height: 0.1452083333333333}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 9]
- [6, 8]
- [6, 9]
- [8, 9]
- [8, 10]
- [9, 10]
