id: syn-3403
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.025889179350344505, volume: 0.002062446290461186,
  height: 0.5406249999999999}
- {id: 1, label: ARM_B, length: 0.17822208273193618, volume: 0.1054139215124606, height: 0.6772629310344827}
- {id: 2, label: LEG_B, length: 0.22166408420872633, volume: 0.2761386422228587, height: 0.24826388888888878}
- {id: 3, label: BODY, length: 0.058242630004683466, volume: 0.13927241478086508,
  height: 0.5941506410256411}
- {id: 4, label: HEAD, length: 0.09033784542625616, volume: 0.11979375537095387, height: 0.8585526315789472}
- {id: 5, label: LEG_A, length: 0.22153291619577267, volume: 0.2531079919793755, height: 0.2436483739837398}
- {id: 6, label: ARM_A, length: 0.17822208273193618, volume: 0.1022629619020338, height: 0.6772629310344829}
- {id: 7, label: UNLABELED, length: 0.025889179350344523, volume: 0.0019478659409911199,
  height: 0.5406249999999999}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
