id: syn-4692
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2085
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2085
nodes:
- {id: 0, label: LEG_A, length: 0.24230702245114835, volume: 0.22868246020476796,
  height: 0.25908333333333333}
- {id: 1, label: LEG_B, length: 0.2438701020124193, volume: 0.2528958971676257, height: 0.2761054421768708}
- {id: 2, label: BODY, length: 0.08735051340558936, volume: 0.20484268739257155, height: 0.675}
- {id: 3, label: ARM_B, length: 0.14973574296476375, volume: 0.10275764143188101,
  height: 0.6976190476190476}
- {id: 4, label: UNLABELED, length: 0.013262618490357847, volume: 0.005306030939391675,
  height: 0.798611111111111}
- {id: 5, label: HEAD, length: 0.08282018368740988, volume: 0.11112771840669607, height: 0.9062499999999999}
- {id: 6, label: ARM_A, length: 0.18065381698831148, volume: 0.09438756445706599,
  height: 0.8933593749999998}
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
