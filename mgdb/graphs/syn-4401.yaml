id: syn-4401
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1650
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1650
nodes:
- {id: 0, label: LOWBODY, length: 0.1219724751760256, volume: 0.3142967145790554,
  height: 0.6493506493506492}
- {id: 1, label: LEG_B, length: 0.24901458569882023, volume: 0.17389630390143737,
  height: 0.23081463990554893}
- {id: 2, label: LEG_A, length: 0.2530633531225948, volume: 0.186088295687885, height: 0.2370884929024463}
- {id: 3, label: BODY, length: 0.015345995965639452, volume: 0.02374229979466119,
  height: 0.8066378066378066}
- {id: 4, label: HEAD, length: 0.07666639759873946, volume: 0.12615503080082136, height: 0.9149659863945577}
- {id: 5, label: ARM_A, length: 0.16536579318627817, volume: 0.1042094455852156, height: 0.796055796055796}
- {id: 6, label: ARM_B, length: 0.11857139925190226, volume: 0.07161190965092402,
  height: 0.7519735166793989}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
