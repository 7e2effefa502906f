id: syn-3662
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: UNLABELED, length: 0.029133298566175355, volume: 0.001734390485629336,
  height: 0.9131944444444445}
- {id: 1, label: UNLABELED, length: 0.022221413979594068, volume: 0.0033448959365708626,
  height: 0.9229166666666667}
- {id: 2, label: ARM_B, length: 0.16319043273796666, volume: 0.1046209117938553, height: 0.7645833333333334}
- {id: 3, label: BODY, length: 0.0658777940692246, volume: 0.14494549058473738, height: 0.5828703703703704}
- {id: 4, label: UNLABELED, length: 0.010692119791493098, volume: 0.0037165510406342913,
  height: 0.6666666666666667}
- {id: 5, label: HEAD, length: 0.09062721718295898, volume: 0.12791129831516354, height: 0.765625}
- {id: 6, label: ARM_A, length: 0.18059299654305802, volume: 0.11285926660059464,
  height: 0.847511574074074}
- {id: 7, label: LEG_B, length: 0.24066748909882069, volume: 0.265671456888008, height: 0.23564369658119655}
- {id: 8, label: LEG_A, length: 0.19699723803070854, volume: 0.23519573835480673,
  height: 0.39566798941798936}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [7, 8]
