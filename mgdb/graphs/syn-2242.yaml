id: syn-2242
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03271494491510621, volume: 0.003439112083789276,
  height: 0.8571428571428571}
- {id: 1, label: ARM_B, length: 0.15718274179622085, volume: 0.1080975457245584, height: 0.8590090090090091}
- {id: 2, label: UNLABELED, length: 0.024409883698846915, volume: 0.0010942629357511334,
  height: 0.8648648648648649}
- {id: 3, label: LOWBODY, length: 0.05448517083579491, volume: 0.12154134750664373,
  height: 0.7027027027027026}
- {id: 4, label: BODY, length: 0.011745130208372714, volume: 0.013678286696889167,
  height: 0.7837837837837838}
- {id: 5, label: HEAD, length: 0.07736806397947751, volume: 0.13545411911833674, height: 0.8986486486486487}
- {id: 6, label: BODY_LEGS, length: 0.24954598805511363, volume: 0.33078005314991404,
  height: 0.3105458399576047}
- {id: 7, label: ARM_A, length: 0.14887768057996154, volume: 0.08832265124277004,
  height: 0.8648648648648652}
- {id: 8, label: LEG_A, length: 0.18654556731715258, volume: 0.19360637798968267,
  height: 0.48301158301158303}
- {id: 9, label: UNLABELED, length: 0.024409883698846908, volume: 0.0012505862122870095,
  height: 0.8648648648648649}
- {id: 10, label: UNLABELED, length: 0.03271494491510622, volume: 0.0027356573393778334,
  height: 0.859073359073359}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 8]
- [7, 9]
- [7, 10]
- [9, 10]
