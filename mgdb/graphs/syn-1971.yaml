id: syn-1971
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat+knee_raised_r+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
  left_arm_pose: knee_raised_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.19116975087968066, volume: 0.1064991807755325, height: 0.7916666666666667}
- {id: 1, label: LEG_B, length: 0.21699184950723893, volume: 0.2594210813762971, height: 0.2263271162123386}
- {id: 2, label: LOWBODY, length: 0.05190673142337361, volume: 0.061350810121973416,
  height: 0.47192513368983957}
- {id: 3, label: UNLABELED, length: 0.011554055604693211, volume: 0.0029127981066812306,
  height: 0.44117647058823534}
- {id: 4, label: BODY, length: 0.05947919611892889, volume: 0.11787729837975604, height: 0.5452488687782806}
- {id: 5, label: LEG_A, length: 0.21419134329132122, volume: 0.24658656471873291,
  height: 0.2212885154061625}
- {id: 6, label: HEAD, length: 0.08225328187033243, volume: 0.116602949208083, height: 0.7785467128027684}
- {id: 7, label: ARM_A, length: 0.1724537913044309, volume: 0.08874931731294373, height: 0.6864186851211074}
edges:
- [0, 4]
- [0, 6]
- [0, 7]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
