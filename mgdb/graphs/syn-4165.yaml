id: syn-4165
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 990
nodes:
- {id: 0, label: LEG_A, length: 0.22464190358032, volume: 0.25389902194025904, height: 0.3662551440329219}
- {id: 1, label: ARM_A, length: 0.1956018867376471, volume: 0.10454665609304785, height: 0.7003367003367004}
- {id: 2, label: LOWBODY, length: 0.09401230273421998, volume: 0.20684641818662436,
  height: 0.6591435185185185}
- {id: 3, label: BODY, length: 0.02088989974049307, volume: 0.021015067406819982,
  height: 0.7847222222222222}
- {id: 4, label: LEG_B, length: 0.2421941827032821, volume: 0.2268041237113402, height: 0.25269164513350556}
- {id: 5, label: HEAD, length: 0.0750716456870724, volume: 0.11260904044409198, height: 0.9027777777777778}
- {id: 6, label: ARM_B, length: 0.1475881788169653, volume: 0.07427967221781655, height: 0.7192028985507247}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
