id: syn-0264
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1852545916545874, volume: 0.10009044317154055, height: 0.5788465416414601}
- {id: 1, label: LEG_B, length: 0.13083529335039937, volume: 0.07039493518239373,
  height: 0.14518179506737858}
- {id: 2, label: LEG_A, length: 0.09281342727224536, volume: 0.17787157069641243,
  height: 0.39746588693957113}
- {id: 3, label: HEAD, length: 0.07420633169032267, volume: 0.10506481760627073, height: 0.8840852130325817}
- {id: 4, label: LOWBODY, length: 0.052437186300336, volume: 0.0514018691588785, height: 0.5058479532163743}
- {id: 5, label: BODY, length: 0.07669953519042788, volume: 0.15179378956888753, height: 0.5976608187134502}
- {id: 6, label: LEG_A, length: 0.21778935651070333, volume: 0.24570394935182396,
  height: 0.24399815327793165}
- {id: 7, label: ARM_A, length: 0.16996427803097788, volume: 0.09767862526379259,
  height: 0.7971823498139288}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 7]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
