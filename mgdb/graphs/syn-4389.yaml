id: syn-4389
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1560
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1560
nodes:
- {id: 0, label: ARM_B, length: 0.1237511035637747, volume: 0.06112406112406112, height: 0.6525404420141262}
- {id: 1, label: LEG_B, length: 0.25205561914407787, volume: 0.24074074074074076,
  height: 0.2673630717108977}
- {id: 2, label: LOWBODY, length: 0.06011657731916483, volume: 0.13468013468013468,
  height: 0.624163715072806}
- {id: 3, label: BODY, length: 0.04118897970467252, volume: 0.06863506863506863, height: 0.7396413110698825}
- {id: 4, label: LEG_A, length: 0.26648910990811614, volume: 0.23556073556073556,
  height: 0.26250345399281555}
- {id: 5, label: HEAD_UPARM, length: 0.0989114507337426, volume: 0.15462315462315462,
  height: 0.8896103896103895}
- {id: 6, label: ARM_A, length: 0.1574871596264513, volume: 0.10463610463610463, height: 0.6915584415584415}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
