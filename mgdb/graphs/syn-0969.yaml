id: syn-0969
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.028508093277714627, volume: 0.0005047955577990914,
  height: 0.984375}
- {id: 1, label: UNLABELED, length: 0.014254046638857305, volume: 0.0010095911155981827,
  height: 0.96875}
- {id: 2, label: UNLABELED, length: 0.020661094396176707, volume: 0.0005047955577990914,
  height: 0.9765625}
- {id: 3, label: ARM_B, length: 0.17876879909261378, volume: 0.1011273767457513, height: 0.7686491935483872}
- {id: 4, label: LEG_B, length: 0.22585079238184125, volume: 0.27645970048796903,
  height: 0.21875000000000003}
- {id: 5, label: BODY, length: 0.05811876468050484, volume: 0.14899882214369845, height: 0.5312499999999999}
- {id: 6, label: UNLABELED, length: 0.015467981590492619, volume: 0.005889281507656065,
  height: 0.6423611111111109}
- {id: 7, label: HEAD, length: 0.08325901403467828, volume: 0.11324247013292948, height: 0.7805555555555554}
- {id: 8, label: LEG_A, length: 0.22166100098386143, volume: 0.2573616018845701, height: 0.2191722972972973}
- {id: 9, label: ARM_A, length: 0.1534504129232592, volume: 0.09490156486622917, height: 0.6020833333333333}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 9]
- [7, 9]
