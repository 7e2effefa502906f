id: syn-1196
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l+lunge_l+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
  left_arm_pose: lunge_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.16841360656751875, volume: 0.10809596549555216,
  height: 0.7781168265039233}
- {id: 1, label: LOWBODY, length: 0.04569679768259241, volume: 0.049510288435618645,
  height: 0.6966966966966966}
- {id: 2, label: LOWBODY, length: 0.04934057496421785, volume: 0.0831161829454578,
  height: 0.6486486486486487}
- {id: 3, label: BODY, length: 0.01769641957403214, volume: 0.014556563932069368,
  height: 0.7364864864864865}
- {id: 4, label: UNLABELED, length: 0.013428380202900662, volume: 0.004852187977356455,
  height: 0.7702702702702702}
- {id: 5, label: LEG_B, length: 0.24118320005010335, volume: 0.27891095336508215,
  height: 0.2846463484761356}
- {id: 6, label: HEAD, length: 0.08555608994459704, volume: 0.12750471740497799, height: 0.891891891891892}
- {id: 7, label: ARM_A, length: 0.1829856044731783, volume: 0.11169017881211248, height: 0.8680445151033388}
- {id: 8, label: LEG_A, length: 0.19569932654085959, volume: 0.22176296163177284,
  height: 0.4512802275960172}
edges:
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 8]
- [3, 4]
- [3, 7]
- [4, 6]
- [4, 7]
- [5, 8]
