id: syn-1165
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+t_pose+knee_raised_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: t_pose
  left_arm_pose: knee_raised_r
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.035684266770224744, volume: 0.003490096850187593,
  height: 0.9801587301587302}
- {id: 1, label: ARM_B, length: 0.14816397404543602, volume: 0.10321961434429805,
  height: 0.897119341563786}
- {id: 2, label: UNLABELED, length: 0.018319115962143268, volume: 0.0006980193700375186,
  height: 0.9722222222222222}
- {id: 3, label: LEG_B, length: 0.22856372874621309, volume: 0.24116569234796265,
  height: 0.2602657004830917}
- {id: 4, label: BODY, length: 0.06378803879258857, volume: 0.17843120146584068, height: 0.6675925925925928}
- {id: 5, label: HEAD, length: 0.11652107339987428, volume: 0.13227467062210976, height: 0.923611111111111}
- {id: 6, label: LEG_A, length: 0.2256154461746939, volume: 0.23017188726987173, height: 0.2602657004830917}
- {id: 7, label: ARM_A, length: 0.16334435610882622, volume: 0.11054881772969198,
  height: 0.8385416666666667}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
