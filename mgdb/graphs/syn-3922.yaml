id: syn-3922
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2550
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2550
nodes:
- {id: 0, label: LEG_A, length: 0.22179513253837624, volume: 0.25998381003777654,
  height: 0.36734068627450966}
- {id: 1, label: LEG_B, length: 0.2592913199958148, volume: 0.2553966540744738, height: 0.28601507092198564}
- {id: 2, label: LOWBODY, length: 0.06113378746226891, volume: 0.14854290339989207,
  height: 0.6996527777777777}
- {id: 3, label: ARM_B, length: 0.15676877730760228, volume: 0.11036157582298974,
  height: 0.7060416666666666}
- {id: 4, label: LOWBODY, length: 0.022118188234616424, volume: 0.023475445223961142,
  height: 0.7821180555555555}
- {id: 5, label: ARM_A, length: 0.1523366293065591, volume: 0.06867242309767943, height: 0.7103125}
- {id: 6, label: HEAD, length: 0.08386559630647261, volume: 0.11953588774959524, height: 0.8953125}
- {id: 7, label: BODY, length: 0.04269056884828952, volume: 0.014031300593631947,
  height: 0.8069196428571429}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
