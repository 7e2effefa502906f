id: syn-4687
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1185
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1185
nodes:
- {id: 0, label: ARM_A, length: 0.17392465233795132, volume: 0.10269283432222731,
  height: 0.8336805555555554}
- {id: 1, label: LEG_A, length: 0.22221247858518325, volume: 0.22029514681271872,
  height: 0.24567901234567902}
- {id: 2, label: HEAD, length: 0.08030923928490238, volume: 0.12848014605203104, height: 0.8160493827160493}
- {id: 3, label: BODY, length: 0.09549494574216538, volume: 0.22303362239464478, height: 0.5950000000000001}
- {id: 4, label: LEG_B, length: 0.24035843872791995, volume: 0.22927126122014302,
  height: 0.2344671201814059}
- {id: 5, label: ARM_B, length: 0.16357033202333, volume: 0.09470561387494296, height: 0.848148148148148}
- {id: 6, label: UNLABELED, length: 0.024129913298547686, volume: 0.0015213753232922564,
  height: 0.9888888888888887}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [5, 6]
