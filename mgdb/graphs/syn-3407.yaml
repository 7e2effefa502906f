id: syn-3407
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.20614106860926432, volume: 0.1109942135718043, height: 0.7864864864864864}
- {id: 1, label: LEG_B, length: 0.21286743971090547, volume: 0.2654743117657373, height: 0.19910714285714284}
- {id: 2, label: BODY, length: 0.059270955664612525, volume: 0.1409784324039979, height: 0.46964285714285725}
- {id: 3, label: HEAD, length: 0.09101552554295954, volume: 0.11929393886258693, height: 0.6868421052631578}
- {id: 4, label: LEG_A, length: 0.21871569078694966, volume: 0.253258518908177, height: 0.19910714285714284}
- {id: 5, label: ARM_A, length: 0.21198931968530849, volume: 0.11000058448769653,
  height: 0.7864864864864864}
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
