id: syn-4668
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 285
nodes:
- {id: 0, label: UNLABELED, length: 0.03566922193195143, volume: 0.00326241134751773,
  height: 0.7480409885473176}
- {id: 1, label: ARM_B, length: 0.1225153616691402, volume: 0.07609929078014184, height: 0.8306482546988875}
- {id: 2, label: LOWARM_A, length: 0.07368941640779268, volume: 0.03056737588652482,
  height: 0.8244076598506979}
- {id: 3, label: HEAD, length: 0.07087978721639225, volume: 0.1052482269503546, height: 0.9177215189873419}
- {id: 4, label: BODY, length: 0.021809846214129888, volume: 0.025390070921985815,
  height: 0.8048523206751054}
- {id: 5, label: LOWBODY, length: 0.08348289710668, volume: 0.19808510638297872, height: 0.6711342764954082}
- {id: 6, label: ARM_A, length: 0.14997578100745318, volume: 0.10950354609929078,
  height: 0.7388487040385776}
- {id: 7, label: LEG_B, length: 0.20742331188521934, volume: 0.22836879432624113,
  height: 0.4963833634719709}
- {id: 8, label: LEG_A, length: 0.2345543765612411, volume: 0.22347517730496452, height: 0.2732067510548523}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
