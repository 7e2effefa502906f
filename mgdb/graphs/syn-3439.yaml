id: syn-3439
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17813822070828078, volume: 0.10310928212162779,
  height: 0.7880824372759857}
- {id: 1, label: LEG_B, length: 0.198576650898589, volume: 0.2584590763603109, height: 0.2574884792626727}
- {id: 2, label: LOWBODY, length: 0.05798463790198697, volume: 0.07721764974851393,
  height: 0.5700992555831266}
- {id: 3, label: BODY, length: 0.05242133190523442, volume: 0.08321902149062642, height: 0.6135235732009925}
- {id: 4, label: HEAD, length: 0.13187081130919756, volume: 0.1340877914951989, height: 0.9091397849462365}
- {id: 5, label: LEG_A, length: 0.20131863818686513, volume: 0.24702789208962045,
  height: 0.2574884792626727}
- {id: 6, label: ARM_A, length: 0.17968970908984608, volume: 0.09687928669410151,
  height: 0.7858422939068103}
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
