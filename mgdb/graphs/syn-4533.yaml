id: syn-4533
topology: BODY_ARM+BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 1095
nodes:
- {id: 0, label: BODY_ARM, length: 0.16421492554108044, volume: 0.1341914857815918,
  height: 0.592777085927771}
- {id: 1, label: LEG_B, length: 0.2264295350855988, volume: 0.14319367322900894, height: 0.1998388396454473}
- {id: 2, label: LEG_A, length: 0.23973722666862213, volume: 0.14504459027427227,
  height: 0.20626223091976517}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.19878505469158475, volume: 0.36631330977620735,
  height: 0.8009132420091324}
- {id: 4, label: BODY_LEGS, length: 0.0834647085074695, volume: 0.1313309776207303,
  height: 0.5011415525114155}
- {id: 5, label: LOWARM_A, length: 0.08736854950564436, volume: 0.07992596331818948,
  height: 0.565068493150685}
edges:
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
