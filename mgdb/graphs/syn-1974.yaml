id: syn-1974
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+t_pose+knee_raised_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: t_pose
  left_arm_pose: knee_raised_r
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02168069419518707, volume: 0.0013449899125756557,
  height: 0.9684210526315787}
- {id: 1, label: UNLABELED, length: 0.016451723666351604, volume: 0.0007685656643289462,
  height: 0.9802631578947368}
- {id: 2, label: ARM_B, length: 0.15168202054039434, volume: 0.08550293015659526,
  height: 0.905409356725146}
- {id: 3, label: HEAD, length: 0.11407474095299704, volume: 0.11682198097799981, height: 0.9309687261632339}
- {id: 4, label: LEG_B, length: 0.23350018202372905, volume: 0.25343452781247, height: 0.2713815789473684}
- {id: 5, label: BODY, length: 0.014470344465277542, volume: 0.010952060716687482,
  height: 0.7909356725146198}
- {id: 6, label: LOWBODY, length: 0.0644482387889959, volume: 0.18195792102987798,
  height: 0.6776315789473685}
- {id: 7, label: LEG_A, length: 0.23311777598380648, volume: 0.24305889134402922,
  height: 0.2713815789473684}
- {id: 8, label: ARM_A, length: 0.1505742793832609, volume: 0.10615813238543567, height: 0.8307017543859646}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
