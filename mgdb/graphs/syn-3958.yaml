id: syn-3958
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3630
nodes:
- {id: 0, label: LEG_B, length: 0.2237532243070557, volume: 0.23486288351887047, height: 0.2278659611992944}
- {id: 1, label: LEG_A, length: 0.21439679527069042, volume: 0.24463752375780612,
  height: 0.266066589237321}
- {id: 2, label: BODY, length: 0.07763267732807935, volume: 0.19875101819169155, height: 0.5835978835978834}
- {id: 3, label: HEAD, length: 0.10411584252555216, volume: 0.13019277762693457, height: 0.7969924812030075}
- {id: 4, label: ARM_A, length: 0.19018718885742486, volume: 0.0919087700244366, height: 0.8348694316436251}
- {id: 5, label: ARM_B, length: 0.18991427171119754, volume: 0.09964702688026067,
  height: 0.8185425685425685}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
