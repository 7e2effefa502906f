id: syn-1836
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17120028328113837, volume: 0.10409312088541169,
  height: 0.7848731884057971}
- {id: 1, label: BODY, length: 0.08531931099557126, volume: 0.18977196832363322, height: 0.6313405797101449}
- {id: 2, label: HEAD, length: 0.08268383243211634, volume: 0.12126705467035587, height: 0.8832054560954818}
- {id: 3, label: LEG_B, length: 0.249076607696989, volume: 0.25493750596317144, height: 0.2615436467812605}
- {id: 4, label: ARM_A, length: 0.1787057744231381, volume: 0.10476099608815953, height: 0.7826086956521738}
- {id: 5, label: LEG_A, length: 0.2330141911710468, volume: 0.2251693540692682, height: 0.2732919254658385}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
