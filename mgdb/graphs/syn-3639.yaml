id: syn-3639
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat+kick_r+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
  left_arm_pose: kick_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.016564989616084824, volume: 0.00040492855903279915,
  height: 0.9794520547945206}
- {id: 1, label: UNLABELED, length: 0.02075946038311442, volume: 0.0008098571180655983,
  height: 0.9794520547945206}
- {id: 2, label: ARM_B, length: 0.20159924486803393, volume: 0.10638051715161682,
  height: 0.7645316549426138}
- {id: 3, label: LEG_B, length: 0.21290635523192727, volume: 0.26858332851275524,
  height: 0.21819960861056747}
- {id: 4, label: BODY, length: 0.05928179132893151, volume: 0.14247700584254064, height: 0.5146771037181997}
- {id: 5, label: HEAD, length: 0.08772246569182267, volume: 0.11991670041071324, height: 0.7527036770007208}
- {id: 6, label: LEG_A, length: 0.21583101534615795, volume: 0.2543529820096026, height: 0.21885192433137632}
- {id: 7, label: ARM_A, length: 0.18533467753392732, volume: 0.10707468039567304,
  height: 0.655968688845401}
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
