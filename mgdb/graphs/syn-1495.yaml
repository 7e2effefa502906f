id: syn-1495
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.18561317160432853, volume: 0.10327455919395463,
  height: 0.7638181475193361}
- {id: 1, label: LEG_B, length: 0.2402177590721632, volume: 0.2527707808564232, height: 0.25132598939208484}
- {id: 2, label: BODY, length: 0.08332810680659042, volume: 0.202896725440806, height: 0.6322669418644651}
- {id: 3, label: LEG_A, length: 0.2402177590721632, volume: 0.23866498740554154, height: 0.25132598939208484}
- {id: 4, label: HEAD_UPARM, length: 0.25062320344475464, volume: 0.20239294710327455,
  height: 0.9514062935115565}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
