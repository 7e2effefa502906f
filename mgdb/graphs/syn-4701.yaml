id: syn-4701
topology: BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 285
nodes:
- {id: 0, label: LEG_A, length: 0.15548163090425013, volume: 0.12051885111538736,
  height: 0.5366233766233767}
- {id: 1, label: LEG_B, length: 0.21590160587392446, volume: 0.14467963794455138,
  height: 0.2337662337662337}
- {id: 2, label: LEG_A, length: 0.035766839761221116, volume: 0.041622122443161574,
  height: 0.49999999999999994}
- {id: 3, label: BODY, length: 0.020536987340988442, volume: 0.022877913192217235,
  height: 0.551948051948052}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.21685110410370875, volume: 0.41472453852184454,
  height: 0.7918367346938775}
- {id: 5, label: LOWBODY, length: 0.020070466758217758, volume: 0.02173758107048678,
  height: 0.5227272727272727}
- {id: 6, label: LEG_A, length: 0.26963134123877375, volume: 0.15544152234338252,
  height: 0.22614342179559568}
- {id: 7, label: LEG_B, length: 0.06576002401891574, volume: 0.07839783336896872,
  height: 0.5051948051948053}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
