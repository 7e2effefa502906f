id: syn-1557
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_l+walk_l+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_l
  left_arm_pose: walk_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: LEG_B, length: 0.2379815071994033, volume: 0.22598195329087048, height: 0.27634611355541583}
- {id: 1, label: BODY, length: 0.0849763560644729, volume: 0.2339437367303609, height: 0.6759406465288819}
- {id: 2, label: ARM_B, length: 0.18262713834667618, volume: 0.10270700636942674,
  height: 0.7628145386766075}
- {id: 3, label: HEAD, length: 0.07868006013300367, volume: 0.1131900212314225, height: 0.9045045045045045}
- {id: 4, label: LEG_A, length: 0.2585448690286918, volume: 0.24004777070063693, height: 0.2608778991757714}
- {id: 5, label: ARM_A, length: 0.15719006922775214, volume: 0.08412951167728237,
  height: 0.7212212212212212}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 5]
