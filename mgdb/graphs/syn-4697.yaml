id: syn-4697
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2985
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2985
nodes:
- {id: 0, label: LEG_B, length: 0.22138583349186217, volume: 0.22512282760137864,
  height: 0.2584201388888889}
- {id: 1, label: LOWBODY, length: 0.012849250464640381, volume: 0.01312605411747452,
  height: 0.5722222222222222}
- {id: 2, label: LOWBODY, length: 0.08291853684738942, volume: 0.058590599105375084,
  height: 0.6235294117647057}
- {id: 3, label: BODY, length: 0.06602582043486914, volume: 0.12620077729705947, height: 0.6758333333333333}
- {id: 4, label: ARM_B, length: 0.177157954838513, volume: 0.11307472317958496, height: 0.7785714285714286}
- {id: 5, label: LEG_A, length: 0.22084562305311803, volume: 0.2317958495270221, height: 0.26471631205673746}
- {id: 6, label: HEAD_UPARM, length: 0.08620325639323449, volume: 0.15501943242648678,
  height: 0.8930555555555555}
- {id: 7, label: ARM_A, length: 0.13261372447637335, volume: 0.07706973674561854,
  height: 0.7134615384615385}
edges:
- [0, 1]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 6]
- [4, 7]
- [6, 7]
