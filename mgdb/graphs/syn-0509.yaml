id: syn-0509
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19040804937309241, volume: 0.1055345117845118, height: 0.8064692982456141}
- {id: 1, label: LEG_B, length: 0.22866243403993605, volume: 0.2547348484848485, height: 0.2525990903183886}
- {id: 2, label: BODY, length: 0.06986110161420583, volume: 0.16298400673400676, height: 0.5969410706252811}
- {id: 3, label: HEAD, length: 0.09177794349590684, volume: 0.11700336700336701, height: 0.8673245614035089}
- {id: 4, label: LEG_A, length: 0.2288824221037663, volume: 0.25883838383838387, height: 0.2581002054686266}
- {id: 5, label: ARM_A, length: 0.19040804937309244, volume: 0.10090488215488216,
  height: 0.8064692982456141}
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
