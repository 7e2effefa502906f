id: syn-4702
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1365
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1365
nodes:
- {id: 0, label: HEAD, length: 0.07311523728271252, volume: 0.11532836039198475, height: 0.806857638888889}
- {id: 1, label: ARM_A, length: 0.200577638244521, volume: 0.11525522890156499, height: 0.7994123931623932}
- {id: 2, label: BODY_LEGS, length: 0.137789375028075, volume: 0.348032762907708,
  height: 0.5520833333333333}
- {id: 3, label: UNLABELED, length: 0.012846860390616785, volume: 0.006728097118619276,
  height: 0.7094907407407407}
- {id: 4, label: ARM_B, length: 0.18057685051641287, volume: 0.09507093754570715,
  height: 0.8525985663082438}
- {id: 5, label: LEG_A, length: 0.19933798570584382, volume: 0.16205938277022083,
  height: 0.19867886178861788}
- {id: 6, label: LEG_B, length: 0.19575605283181807, volume: 0.1575252303641948, height: 0.1891957364341085}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
