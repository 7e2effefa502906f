id: syn-3412
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1572553764624773, volume: 0.09999422332620875, height: 0.8039468039468038}
- {id: 1, label: UNLABELED, length: 0.02419205367974467, volume: 0.011957714747848187,
  height: 0.6031746031746031}
- {id: 2, label: LEG_B, length: 0.17855217023211634, volume: 0.2605857547224308, height: 0.25302343159486007}
- {id: 3, label: LOWBODY, length: 0.029087022513561763, volume: 0.0337935416787014,
  height: 0.5272108843537415}
- {id: 4, label: BODY, length: 0.064113191207416, volume: 0.03575761076771994, height: 0.6596119929453262}
- {id: 5, label: LOWBODY, length: 0.036387424795460366, volume: 0.06562301426838425,
  height: 0.5785714285714285}
- {id: 6, label: UNLABELED, length: 0.016232225407290697, volume: 0.006932008549477209,
  height: 0.6785714285714286}
- {id: 7, label: HEAD, length: 0.1292589127264261, volume: 0.13165039570215467, height: 0.9072420634920635}
- {id: 8, label: UNLABELED, length: 0.02419205367974467, volume: 0.009589278493443473,
  height: 0.6031746031746031}
- {id: 9, label: LEG_A, length: 0.18347419283328462, volume: 0.2498411414707411, height: 0.25302343159486007}
- {id: 10, label: ARM_A, length: 0.1572553764624773, volume: 0.09427531627289004,
  height: 0.803088803088803}
edges:
- [0, 6]
- [0, 7]
- [0, 10]
- [1, 3]
- [1, 8]
- [2, 3]
- [2, 5]
- [2, 9]
- [3, 5]
- [3, 8]
- [3, 9]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 9]
- [6, 7]
- [6, 10]
- [7, 10]
