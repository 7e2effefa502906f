id: syn-2203
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19353001355849744, volume: 0.10647938377888538,
  height: 0.8256640478862702}
- {id: 1, label: LEG_B, length: 0.21413101850317778, volume: 0.2331218849116448, height: 0.22873799725651578}
- {id: 2, label: BODY, length: 0.08738955662755475, volume: 0.1958163419423048, height: 0.5192447349310094}
- {id: 3, label: HEAD, length: 0.08363289496475172, volume: 0.1292856064038665, height: 0.74001452432825}
- {id: 4, label: LEG_A, length: 0.2273711008355129, volume: 0.2304032623470775, height: 0.22310405643738976}
- {id: 5, label: ARM_A, length: 0.19394541551050526, volume: 0.10489352061622113,
  height: 0.8256640478862702}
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
