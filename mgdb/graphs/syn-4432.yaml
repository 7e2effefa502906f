id: syn-4432
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2850
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2850
nodes:
- {id: 0, label: BODY, length: 0.05872175749308609, volume: 0.05153538050734313, height: 0.7315230224321134}
- {id: 1, label: LEG_A, length: 0.2348301358125512, volume: 0.2551401869158879, height: 0.26250345399281555}
- {id: 2, label: LEG_B, length: 0.23491471923496812, volume: 0.2296395193591456, height: 0.2673630717108977}
- {id: 3, label: LOWBODY, length: 0.07048902030637867, volume: 0.16675567423230975,
  height: 0.6507359307359307}
- {id: 4, label: HEAD, length: 0.0923429247569022, volume: 0.12830440587449934, height: 0.8886002886002884}
- {id: 5, label: ARM_B, length: 0.15022555380529204, volume: 0.07556742323097465,
  height: 0.8263450834879408}
- {id: 6, label: ARM_A, length: 0.15847588859082157, volume: 0.0930574098798398, height: 0.8356215213358072}
edges:
- [0, 3]
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
