id: syn-3960
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3690
nodes:
- {id: 0, label: LEG_B, length: 0.2383278880582354, volume: 0.23707473881596575, height: 0.23533990659055515}
- {id: 1, label: LOWBODY, length: 0.08439570428323177, volume: 0.1936780069649076,
  height: 0.6036585365853658}
- {id: 2, label: LEG_A, length: 0.25242068463661926, volume: 0.2504687918564158, height: 0.24468085106382978}
- {id: 3, label: ARM_B, length: 0.17124645549368264, volume: 0.08692740423252077,
  height: 0.8365853658536584}
- {id: 4, label: BODY, length: 0.016769559882344822, volume: 0.014465577283686045,
  height: 0.7073170731707317}
- {id: 5, label: HEAD, length: 0.07680884712483264, volume: 0.12309134744173587, height: 0.8048780487804879}
- {id: 6, label: ARM_A, length: 0.16003086052105367, volume: 0.09429413340476829,
  height: 0.8061396131202692}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
