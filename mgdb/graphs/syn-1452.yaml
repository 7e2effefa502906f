id: syn-1452
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1910541207137018, volume: 0.10458115183246074, height: 0.5344776995305165}
- {id: 1, label: HEAD, length: 0.09295924878279146, volume: 0.10903141361256545, height: 0.7388497652582161}
- {id: 2, label: BODY, length: 0.0933874750648424, volume: 0.2018324607329843, height: 0.5073184203258769}
- {id: 3, label: LEG_B, length: 0.22933914040100448, volume: 0.26413612565445027,
  height: 0.20209629872256799}
- {id: 4, label: ARM_A, length: 0.1606783607832571, volume: 0.07185863874345551, height: 0.8165536428447228}
- {id: 5, label: LEG_A, length: 0.23258165425440272, volume: 0.24856020942408377,
  height: 0.2017687520471667}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
