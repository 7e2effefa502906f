id: syn-0520
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17757154811861922, volume: 0.10537026568682872,
  height: 0.8352941176470589}
- {id: 1, label: LEG_B, length: 0.26702972020995785, volume: 0.26466930469191635,
  height: 0.23186274509803928}
- {id: 2, label: BODY, length: 0.07079780280129495, volume: 0.15941209723007352, height: 0.5831932773109243}
- {id: 3, label: HEAD, length: 0.08427282088554217, volume: 0.12119841718485022, height: 0.7698529411764705}
- {id: 4, label: LEG_A, length: 0.21947561547402913, volume: 0.24250989259468628,
  height: 0.3897058823529412}
- {id: 5, label: ARM_A, length: 0.1808524925105567, volume: 0.10684002261164502, height: 0.8352941176470589}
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
