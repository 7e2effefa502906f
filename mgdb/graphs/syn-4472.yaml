id: syn-4472
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2175
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2175
nodes:
- {id: 0, label: LEG_A, length: 0.15196567581787015, volume: 0.17876572594355664,
  height: 0.3944710260499734}
- {id: 1, label: LEG_B, length: 0.060447786150181974, volume: 0.03714722883373003,
  height: 0.11520467836257313}
- {id: 2, label: UNLABELED, length: 0.04065974945409683, volume: 0.002720163209792588,
  height: 0.253411306042885}
- {id: 3, label: ARM_B, length: 0.12124557767080114, volume: 0.09962597755865354,
  height: 0.6924664602683179}
- {id: 4, label: HEAD, length: 0.11497285371281889, volume: 0.17613056783407008, height: 0.8848684210526316}
- {id: 5, label: UNLABELED, length: 0.017789642464790357, volume: 0.0050153009180550845,
  height: 0.736842105263158}
- {id: 6, label: LOWBODY, length: 0.07431310425872208, volume: 0.05763345800748046,
  height: 0.5883040935672514}
- {id: 7, label: BODY, length: 0.017623369462756236, volume: 0.02040122407344441,
  height: 0.6978557504873295}
- {id: 8, label: LOWBODY, length: 0.0378841274273217, volume: 0.09401564093845632,
  height: 0.6237816764132554}
- {id: 9, label: LEG_A, length: 0.2021451500799426, volume: 0.19865691941516495, height: 0.31578947368421056}
- {id: 10, label: ARM_A, length: 0.1080964290558119, volume: 0.10897653859231556,
  height: 0.731359649122807}
- {id: 11, label: LEG_B, length: 0.02479603711426192, volume: 0.011815708942536553,
  height: 0.0280701754385965}
- {id: 12, label: UNLABELED, length: 0.028060497330624237, volume: 0.009095545732743966,
  height: 0.02807017543859649}
edges:
- [0, 1]
- [0, 2]
- [0, 8]
- [0, 9]
- [1, 2]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 10]
- [5, 7]
- [5, 10]
- [6, 7]
- [6, 8]
- [7, 8]
- [8, 9]
- [9, 11]
- [9, 12]
- [11, 12]
