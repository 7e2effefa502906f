id: syn-4699
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 285
nodes:
- {id: 0, label: LEG_A, length: 0.09603523671777421, volume: 0.06509293943034844,
  height: 0.5092592592592593}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2301712857056778, volume: 0.44420100360449505,
  height: 0.7898883009994121}
- {id: 2, label: LEG_B, length: 0.28214513870134805, volume: 0.17577213937380737,
  height: 0.23745731547149976}
- {id: 3, label: UNLABELED, length: 0.019417692782809273, volume: 0.008834546611067922,
  height: 0.5528120713305898}
- {id: 4, label: LEG_A, length: 0.2921895985486867, volume: 0.19125026503639836, height: 0.24875229839768845}
- {id: 5, label: LEG_B, length: 0.08004104754370404, volume: 0.11484910594388298,
  height: 0.5503179947624393}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
