id: syn-1948
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose+walk_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
  left_arm_pose: walk_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.022035123255286344, volume: 0.0013277693474962064,
  height: 0.9558441558441556}
- {id: 1, label: UNLABELED, length: 0.016720671187292733, volume: 0.0007587253414264037,
  height: 0.9675324675324675}
- {id: 2, label: ARM_B, length: 0.1624980688223539, volume: 0.09749620637329288, height: 0.889819857561793}
- {id: 3, label: LEG_B, length: 0.23731736837867762, volume: 0.2497154779969651, height: 0.26785714285714285}
- {id: 4, label: BODY, length: 0.06841257531624699, volume: 0.1868361153262519, height: 0.6696428571428571}
- {id: 5, label: HEAD, length: 0.08125701821319671, volume: 0.11921471927162369, height: 0.8953399541634834}
- {id: 6, label: LEG_A, length: 0.24026951511936478, volume: 0.24345599393019726,
  height: 0.26785714285714285}
- {id: 7, label: ARM_A, length: 0.17148965970758104, volume: 0.1011949924127466, height: 0.6822240259740259}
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
