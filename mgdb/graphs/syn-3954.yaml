id: syn-3954
topology: BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3510
nodes:
- {id: 0, label: LEG_A, length: 0.1323581165422936, volume: 0.11054841897233203, height: 0.5286666666666668}
- {id: 1, label: LEG_B, length: 0.224329195518545, volume: 0.14389822134387353, height: 0.2666666666666667}
- {id: 2, label: BODY, length: 0.0325831752081156, volume: 0.03347332015810277, height: 0.536}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.18383294079616402, volume: 0.39476284584980237,
  height: 0.7929166666666667}
- {id: 4, label: LEG_A, length: 0.07197641425922847, volume: 0.10029644268774704,
  height: 0.49454545454545457}
- {id: 5, label: LOWARM_A, length: 0.1516260747943537, volume: 0.10585474308300395,
  height: 0.5478787878787877}
- {id: 6, label: LEG_B, length: 0.20329408288129963, volume: 0.11116600790513835,
  height: 0.1955555555555556}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
