id: syn-4235
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_A, length: 0.17549387127757024, volume: 0.08547245733314833,
  height: 0.8490328006728343}
- {id: 1, label: HEAD, length: 0.08378971357606405, volume: 0.11821839877896488, height: 0.840650406504065}
- {id: 2, label: BODY, length: 0.06635069400336499, volume: 0.13847648119883446, height: 0.6729490022172949}
- {id: 3, label: ARM_B, length: 0.19663876153329016, volume: 0.09435271264048842,
  height: 0.7984218077474893}
- {id: 4, label: BODY_LEGS, length: 0.30098506379079915, volume: 0.38601359789093936,
  height: 0.28876306620209063}
- {id: 5, label: LEG_A, length: 0.17674189581891137, volume: 0.17746635215762452,
  height: 0.7878048780487805}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
