id: syn-4152
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_B, length: 0.19498839816552763, volume: 0.08464154892726322,
  height: 0.7619895536562203}
- {id: 1, label: BODY, length: 0.01771232669796328, volume: 0.020800627943485087,
  height: 0.7450142450142451}
- {id: 2, label: HEAD, length: 0.07235096314638778, volume: 0.11826268969126114, height: 0.8458251150558841}
- {id: 3, label: LEG_B, length: 0.21200238067797633, volume: 0.1686289900575615, height: 0.20107962213225364}
- {id: 4, label: BODY_LEGS, length: 0.12526864936892693, volume: 0.3449764521193093,
  height: 0.5772946859903382}
- {id: 5, label: LEG_A, length: 0.20040442230719102, volume: 0.15293040293040294,
  height: 0.23491704374057312}
- {id: 6, label: ARM_A, length: 0.17727285963602707, volume: 0.10975928833071691,
  height: 0.8757631257631258}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
