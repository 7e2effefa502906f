id: syn-4229
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 630
nodes:
- {id: 0, label: ARM_B, length: 0.15859556388299698, volume: 0.09174191859704227,
  height: 0.7617521367521367}
- {id: 1, label: LEG_B, length: 0.20671578864739681, volume: 0.18662478733150112,
  height: 0.2638888888888889}
- {id: 2, label: BODY, length: 0.1274342485626741, volume: 0.32535008506739954, height: 0.6476139601139601}
- {id: 3, label: HEAD, length: 0.07268470278012058, volume: 0.10888627143044105, height: 0.9094017094017094}
- {id: 4, label: LEG_A, length: 0.22125707387891594, volume: 0.18570867687475462,
  height: 0.24305555555555552}
- {id: 5, label: ARM_A, length: 0.17548337703874786, volume: 0.09972516686297604,
  height: 0.7961124896608769}
- {id: 6, label: UNLABELED, length: 0.03782924520914779, volume: 0.0019630938358853552,
  height: 0.694139194139194}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [5, 6]
