id: syn-1163
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat+knee_raised_r+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
  left_arm_pose: knee_raised_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.027772554492008335, volume: 0.0005030181086519114,
  height: 0.984375}
- {id: 1, label: UNLABELED, length: 0.013886277246004167, volume: 0.0010060362173038228,
  height: 0.96875}
- {id: 2, label: UNLABELED, length: 0.020128016433526474, volume: 0.0005030181086519114,
  height: 0.9765625}
- {id: 3, label: ARM_B, length: 0.1803981152700871, volume: 0.10622065727699528, height: 0.763671875}
- {id: 4, label: LEG_B, length: 0.22002360443345595, volume: 0.2652582159624413, height: 0.21875000000000003}
- {id: 5, label: LOWBODY, length: 0.05403382640972563, volume: 0.13933601609657947,
  height: 0.5234374999999999}
- {id: 6, label: LEG_A, length: 0.22541461519964243, volume: 0.255533199195171, height: 0.22368421052631576}
- {id: 7, label: BODY, length: 0.015289076116963706, volume: 0.009808853118712274,
  height: 0.6249999999999999}
- {id: 8, label: HEAD, length: 0.08987628317088371, volume: 0.12961099932930917, height: 0.765625}
- {id: 9, label: ARM_A, length: 0.15317763122770248, volume: 0.09221998658618377,
  height: 0.6796874999999999}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
