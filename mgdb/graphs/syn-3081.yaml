id: syn-3081
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
nodes:
- {id: 0, label: UNLABELED, length: 0.02302648585486817, volume: 0.001193406429477139,
  height: 0.4789473684210526}
- {id: 1, label: UNLABELED, length: 0.04187012821112218, volume: 0.002908928171850526,
  height: 0.4631578947368421}
- {id: 2, label: ARM_B, length: 0.2055094627967778, volume: 0.09778473931528307, height: 0.6268251273344654}
- {id: 3, label: BODY_LEGS, length: 0.3967623318131679, volume: 0.6850152905198776,
  height: 0.3267871170463472}
- {id: 4, label: UNLABELED, length: 0.014281121002252468, volume: 0.004848213619750876,
  height: 0.6842105263157895}
- {id: 5, label: HEAD, length: 0.10564855532344063, volume: 0.11225479227269337, height: 0.7736842105263159}
- {id: 6, label: ARM_A, length: 0.21290191499837074, volume: 0.09599462967106735,
  height: 0.8424448217317488}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
