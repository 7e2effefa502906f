id: syn-3208
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.1721852492505414, volume: 0.11023500309214596, height: 0.7695238095238095}
- {id: 1, label: LEG_B, length: 0.23617524219800823, volume: 0.25502473716759433,
  height: 0.2773584905660377}
- {id: 2, label: LOWBODY, length: 0.06327160680512361, volume: 0.1564625850340136,
  height: 0.6693452380952382}
- {id: 3, label: BODY, length: 0.012686500781162208, volume: 0.016774891774891776,
  height: 0.773611111111111}
- {id: 4, label: HEAD, length: 0.08654119326151202, volume: 0.12963821892393323, height: 0.8937499999999999}
- {id: 5, label: LEG_A, length: 0.23617524219800817, volume: 0.24474335188620905,
  height: 0.27712264150943394}
- {id: 6, label: ARM_A, length: 0.19296496550564454, volume: 0.08712121212121213,
  height: 0.8518292682926828}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
