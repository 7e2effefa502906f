id: syn-4579
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2355
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2355
nodes:
- {id: 0, label: LEG_A, length: 0.25025366277613725, volume: 0.228035790370686, height: 0.2721254355400697}
- {id: 1, label: LEG_B, length: 0.25200971773019776, volume: 0.22343417128248833,
  height: 0.27964285714285714}
- {id: 2, label: LOWBODY, length: 0.09079281266090214, volume: 0.21354921175969324,
  height: 0.6719887955182072}
- {id: 3, label: ARM_A, length: 0.15213288051534643, volume: 0.09416276097145292,
  height: 0.84004329004329}
- {id: 4, label: BODY, length: 0.03332818078673594, volume: 0.0293992330634853, height: 0.8057142857142857}
- {id: 5, label: HEAD, length: 0.08409394045621611, volume: 0.1292714103110354, height: 0.9135531135531136}
- {id: 6, label: ARM_B, length: 0.13738880507446435, volume: 0.08214742224115894,
  height: 0.7837092731829574}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
