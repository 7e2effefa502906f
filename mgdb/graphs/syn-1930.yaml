id: syn-1930
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+t_pose+arms_forward+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: t_pose
  left_arm_pose: arms_forward
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.020964840293855293, volume: 0.0013506994693680654,
  height: 0.9684210526315787}
- {id: 1, label: UNLABELED, length: 0.01590852009251011, volume: 0.0007718282682103231,
  height: 0.9802631578947368}
- {id: 2, label: ARM_B, length: 0.15458605905570977, volume: 0.09319826338639652,
  height: 0.9015280135823429}
- {id: 3, label: LEG_B, length: 0.22579046503964498, volume: 0.25373854317414374,
  height: 0.2713815789473684}
- {id: 4, label: BODY, length: 0.06833750965856246, volume: 0.19257115291847562, height: 0.678453947368421}
- {id: 5, label: HEAD, length: 0.1194283129851679, volume: 0.11760733236854799, height: 0.9299999999999998}
- {id: 6, label: LEG_A, length: 0.22542068529540774, volume: 0.24409068982151472,
  height: 0.2713815789473684}
- {id: 7, label: ARM_A, length: 0.16956360757914177, volume: 0.09667149059334296,
  height: 0.8515037593984961}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
