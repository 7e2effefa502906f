id: syn-4659
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 285
nodes:
- {id: 0, label: LEG_A, length: 0.21741547590960833, volume: 0.19206966033390901,
  height: 0.24509803921568632}
- {id: 1, label: ARM_A, length: 0.2123017352209947, volume: 0.1211859527921704, height: 0.8068362480127185}
- {id: 2, label: LOWBODY, length: 0.11050609831952911, volume: 0.28367875647668395,
  height: 0.6760037348272643}
- {id: 3, label: LEG_B, length: 0.21121523268973103, volume: 0.1933649971214738, height: 0.2824929971988796}
- {id: 4, label: BODY, length: 0.0206039803111073, volume: 0.024323546344271727, height: 0.8455882352941176}
- {id: 5, label: HEAD, length: 0.0691130459805963, volume: 0.10780080598733446, height: 0.9468325791855204}
- {id: 6, label: ARM_B, length: 0.15884443156843348, volume: 0.07757628094415658,
  height: 0.7799773755656111}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
