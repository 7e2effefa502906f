id: syn-4584
topology: ARM*2+BODY_LEGS+HEAD+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1635
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1635
nodes:
- {id: 0, label: LEG_B, length: 0.20125052994420514, volume: 0.1471995969434881, height: 0.20657276995305168}
- {id: 1, label: BODY_LEGS, length: 0.1445982283820896, volume: 0.3661936350659165,
  height: 0.6271217045864934}
- {id: 2, label: ARM_B, length: 0.030576087862144375, volume: 0.046603409186329665,
  height: 0.8450704225352113}
- {id: 3, label: HEAD, length: 0.05493924119881611, volume: 0.11243597279368545, height: 0.9426186750130412}
- {id: 4, label: LEG_A, length: 0.2049576437708472, volume: 0.14686371651691998, height: 0.20098972211648275}
- {id: 5, label: ARM_A, length: 0.17602699697962212, volume: 0.11176421194054917,
  height: 0.7865526492287056}
- {id: 6, label: ARM_A, length: 0.04014588212864132, volume: 0.04064153161474515,
  height: 0.8881064162754305}
- {id: 7, label: LOWARM_A, length: 0.11401598453601552, volume: 0.022587958686707533,
  height: 0.8922535211267606}
- {id: 8, label: UNLABELED, length: 0.03348940519761856, volume: 0.00570996725165841,
  height: 0.9225352112676057}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 6]
- [6, 7]
- [6, 8]
- [7, 8]
