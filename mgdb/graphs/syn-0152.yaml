id: syn-0152
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17319112854431643, volume: 0.09285714285714285,
  height: 0.7724780701754386}
- {id: 1, label: LEG_B, length: 0.22799772630414966, volume: 0.26063829787234044,
  height: 0.2444598337950138}
- {id: 2, label: LOWBODY, length: 0.06717915552584384, volume: 0.0694528875379939,
  height: 0.5593792172739541}
- {id: 3, label: BODY, length: 0.06552014274528802, volume: 0.1317629179331307, height: 0.6058897243107769}
- {id: 4, label: HEAD, length: 0.07548648097935902, volume: 0.1088145896656535, height: 0.8760233918128657}
- {id: 5, label: LEG_A, length: 0.22109745567933636, volume: 0.24680851063829784,
  height: 0.2444598337950138}
- {id: 6, label: ARM_A, length: 0.16952791022170668, volume: 0.08966565349544073,
  height: 0.7724780701754386}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
