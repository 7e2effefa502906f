id: syn-3149
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17391235729395949, volume: 0.11524005389688674,
  height: 0.5866004962779157}
- {id: 1, label: LEG_B, length: 0.14265698648242375, volume: 0.08190908446209488,
  height: 0.16538461538461535}
- {id: 2, label: LEG_A, length: 0.08720658258446085, volume: 0.17828522799801433,
  height: 0.4067307692307693}
- {id: 3, label: HEAD, length: 0.08826577303153857, volume: 0.12871427558329193, height: 0.8615384615384615}
- {id: 4, label: BODY, length: 0.06102776704500312, volume: 0.1366569746826466, height: 0.5846153846153846}
- {id: 5, label: UNLABELED, length: 0.012596865134600267, volume: 0.007871782143110417,
  height: 0.7076923076923076}
- {id: 6, label: LEG_A, length: 0.2359115976967036, volume: 0.2533153677044181, height: 0.24370629370629363}
- {id: 7, label: ARM_A, length: 0.17322834046210991, volume: 0.09665981136089638,
  height: 0.7881318681318682}
- {id: 8, label: UNLABELED, length: 0.025193730269200493, volume: 0.001347422168640522,
  height: 0.7938461538461539}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
