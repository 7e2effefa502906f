id: syn-4414
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2310
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2310
nodes:
- {id: 0, label: LEG_A, length: 0.24595466567868793, volume: 0.23921052631578948,
  height: 0.2678079496261313}
- {id: 1, label: LEG_B, length: 0.24425631789045932, volume: 0.24710526315789474,
  height: 0.2728279472465518}
- {id: 2, label: LOWBODY, length: 0.07292686665532679, volume: 0.16960526315789476,
  height: 0.6427025355596783}
- {id: 3, label: ARM_A, length: 0.16655331312711133, volume: 0.075, height: 0.8718935385602052}
- {id: 4, label: BODY, length: 0.01856464045603084, volume: 0.0175, height: 0.7505411255411255}
- {id: 5, label: HEAD, length: 0.07692727236542037, volume: 0.12276315789473685, height: 0.8633271490414346}
- {id: 6, label: ARM_B, length: 0.04295808727861273, volume: 0.06631578947368422,
  height: 0.7524350649350648}
- {id: 7, label: ARM_A, length: 0.13185883654835054, volume: 0.0625, height: 0.7370129870129869}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
