id: syn-4604
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1005
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1005
nodes:
- {id: 0, label: LEG_B, length: 0.20342797099715665, volume: 0.21354166666666666,
  height: 0.3754184600669535}
- {id: 1, label: LEG_A, length: 0.22455704959582048, volume: 0.20442708333333331,
  height: 0.3480392156862746}
- {id: 2, label: BODY, length: 0.09061080769543076, volume: 0.23292824074074073, height: 0.8592728758169934}
- {id: 3, label: ARM_B, length: 0.18380499109408993, volume: 0.09960937499999999,
  height: 0.7525531045751634}
- {id: 4, label: ARM_A, length: 0.20617012087036102, volume: 0.1060474537037037, height: 0.7446441539578795}
- {id: 5, label: HEAD, length: 0.09142905974714108, volume: 0.14344618055555555, height: 0.9740377632534498}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
