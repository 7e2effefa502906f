id: syn-0701
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.1985428437309083, volume: 0.0980392156862745, height: 0.7922794117647057}
- {id: 1, label: LEG_A, length: 0.22760228985643188, volume: 0.2525283797729618, height: 0.230152027027027}
- {id: 2, label: BODY, length: 0.074618692356968, volume: 0.15810113519091845, height: 0.5245535714285714}
- {id: 3, label: HEAD, length: 0.09063060945244912, volume: 0.12456140350877191, height: 0.7724609375}
- {id: 4, label: LEG_A, length: 0.08737567054907415, volume: 0.1724458204334365, height: 0.3716517857142858}
- {id: 5, label: ARM_A, length: 0.1880242254190535, volume: 0.11620227038183695, height: 0.5225694444444445}
- {id: 6, label: LEG_B, length: 0.1332056686351151, volume: 0.07812177502579978, height: 0.15169270833333337}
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
- [4, 5]
- [4, 6]
- [5, 6]
