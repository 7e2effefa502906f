id: syn-4117
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 840
nodes:
- {id: 0, label: ARM_B, length: 0.17156679087861976, volume: 0.084018022793533, height: 0.8099567099567099}
- {id: 1, label: LEG_B, length: 0.2146935698758262, volume: 0.1808905380333952, height: 0.2239467849223947}
- {id: 2, label: UNLABELED, length: 0.015122083331191496, volume: 0.00993904055128545,
  height: 0.8167388167388168}
- {id: 3, label: HEAD, length: 0.06672605886795069, volume: 0.10058309037900875, height: 0.9155844155844156}
- {id: 4, label: BODY, length: 0.13999116449164367, volume: 0.34362576199310896, height: 0.6367099567099567}
- {id: 5, label: LEG_A, length: 0.2028403890019334, volume: 0.181023058574079, height: 0.273120818575364}
- {id: 6, label: ARM_A, length: 0.18905994355283492, volume: 0.09992048767558973,
  height: 0.8805465367965367}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
