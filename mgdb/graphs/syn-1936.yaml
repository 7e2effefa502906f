id: syn-1936
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_r+arm_raised_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_raised_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18824569713141429, volume: 0.1068272312323978, height: 0.7526595744680852}
- {id: 1, label: LEG_B, length: 0.21859639549971804, volume: 0.23880741963678742,
  height: 0.37161508704061896}
- {id: 2, label: BODY, length: 0.07690548413302555, volume: 0.17199184228416045, height: 0.5591755319148937}
- {id: 3, label: HEAD, length: 0.07298975417137399, volume: 0.12003496163931243, height: 0.7386968085106383}
- {id: 4, label: LEG_A, length: 0.25031477244321937, volume: 0.25473438865689035,
  height: 0.21610346266166042}
- {id: 5, label: ARM_A, length: 0.19294789662124875, volume: 0.10760415655045161,
  height: 0.8241725768321513}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
