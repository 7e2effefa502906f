id: syn-4230
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 660
nodes:
- {id: 0, label: ARM_B, length: 0.17129232992214602, volume: 0.09206557377049182,
  height: 0.8268939393939395}
- {id: 1, label: BODY, length: 0.11990114907557968, volume: 0.32288524590163936, height: 0.6380434782608696}
- {id: 2, label: LEG_B, length: 0.21333657083801774, volume: 0.17626229508196722,
  height: 0.2443452380952381}
- {id: 3, label: HEAD, length: 0.09439460656753301, volume: 0.1194754098360656, height: 0.8992647058823529}
- {id: 4, label: ARM_A, length: 0.1707586797448725, volume: 0.10518032786885247, height: 0.8829166666666666}
- {id: 5, label: LEG_A, length: 0.2303166638518511, volume: 0.18413114754098364, height: 0.2562499999999999}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
