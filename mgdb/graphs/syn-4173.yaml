id: syn-4173
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1020
nodes:
- {id: 0, label: LEG_A, length: 0.023513575098995806, volume: 0.016159575811134957,
  height: 0.14684684684684685}
- {id: 1, label: LEG_B, length: 0.18328081019590495, volume: 0.18671884863022348,
  height: 0.3519948519948519}
- {id: 2, label: UNLABELED, length: 0.021756399004326386, volume: 0.008458527963640956,
  height: 0.15315315315315317}
- {id: 3, label: ARM_A, length: 0.15808020580292034, volume: 0.08799394015907083,
  height: 0.7567567567567567}
- {id: 4, label: LEG_A, length: 0.08361082248743819, volume: 0.034970332028784246,
  height: 0.05574324324324326}
- {id: 5, label: LEG_B, length: 0.14892698206075594, volume: 0.16550940537810885,
  height: 0.33108108108108103}
- {id: 6, label: BODY, length: 0.013882338642965387, volume: 0.01161469511425325,
  height: 0.7972972972972973}
- {id: 7, label: HEAD, length: 0.08242854376223795, volume: 0.10453225602827927, height: 0.9054054054054054}
- {id: 8, label: LOWBODY, length: 0.10975297651606039, volume: 0.2873374573917435,
  height: 0.6486486486486487}
- {id: 9, label: ARM_B, length: 0.17476734642839453, volume: 0.09670496149476077,
  height: 0.7567567567567567}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 8]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [5, 8]
- [6, 7]
- [6, 8]
- [6, 9]
- [8, 9]
