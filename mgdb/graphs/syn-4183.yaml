id: syn-4183
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_B, length: 0.15638083271891906, volume: 0.09220746680030067,
  height: 0.740427927927928}
- {id: 1, label: LEG_B, length: 0.20268241383485477, volume: 0.18980205462290153,
  height: 0.3525138041267073}
- {id: 2, label: HEAD, length: 0.0816183201699059, volume: 0.11250313204710599, height: 0.9054054054054054}
- {id: 3, label: BODY, length: 0.01857188094567546, volume: 0.01591079929842145, height: 0.7957957957957958}
- {id: 4, label: LEG_A, length: 0.23730202786238355, volume: 0.17577048358807315,
  height: 0.23134673134673137}
- {id: 5, label: ARM_A, length: 0.17104373323696861, volume: 0.11325482335254322,
  height: 0.7281209781209782}
- {id: 6, label: LOWBODY, length: 0.13240079123129259, volume: 0.300551240290654,
  height: 0.6353496353496353}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
