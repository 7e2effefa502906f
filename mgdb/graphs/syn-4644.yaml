id: syn-4644
topology: ARM+BODY+BODY_ARM+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:1005
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 1005
nodes:
- {id: 0, label: ARM_A, length: 0.12770631987343062, volume: 0.09224508252317432,
  height: 0.6113547758284601}
- {id: 1, label: LEG_B, length: 0.2691981763512113, volume: 0.19828170924711733, height: 0.28289473684210525}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.14579725109316355, volume: 0.27213806616926667,
  height: 0.8614433811802232}
- {id: 3, label: LOWARM_A, length: 0.0696571404348198, volume: 0.06353153967895094,
  height: 0.5394736842105263}
- {id: 4, label: BODY_ARM, length: 0.07359208873742032, volume: 0.11779335292787699,
  height: 0.6517543859649124}
- {id: 5, label: BODY, length: 0.017701544433370655, volume: 0.01349008968271912,
  height: 0.5789473684210525}
- {id: 6, label: LEG_A, length: 0.2963474790765837, volume: 0.24252015977089453, height: 0.34852374839537864}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
