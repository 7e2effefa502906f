id: syn-2553
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: hand_on_belly_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.21463135270122902, volume: 0.10216652506372131,
  height: 0.7409474206349206}
- {id: 1, label: LEG_B, length: 0.29717755465774437, volume: 0.25860237892948174,
  height: 0.27050264550264547}
- {id: 2, label: BODY_ARM, length: 0.08639528817582943, volume: 0.2060322854715378,
  height: 0.6790382819794585}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.1046182498074529, volume: 0.1860662701784197,
  height: 0.8926482873851296}
- {id: 4, label: LEG_A, length: 0.29717755465774437, volume: 0.2471325403568394, height: 0.27050264550264547}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
