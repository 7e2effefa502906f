id: syn-1403
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1817557681381457, volume: 0.09874693543993464, height: 0.8336353751359188}
- {id: 1, label: LEG_B, length: 0.2603481426195578, volume: 0.2636883682920185, height: 0.2280237937871778}
- {id: 2, label: BODY, length: 0.07867263639691296, volume: 0.19109234540997005, height: 0.5961665565102446}
- {id: 3, label: LEG_A, length: 0.21491596523050333, volume: 0.2431217651865977, height: 0.4107974787613045}
- {id: 4, label: HEAD, length: 0.08255171947673452, volume: 0.10991555434486516, height: 0.7914325842696629}
- {id: 5, label: ARM_A, length: 0.18175576813814567, volume: 0.093435031326614, height: 0.8336353751359188}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
