id: syn-4175
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.16762575231629911, volume: 0.11475195822454307,
  height: 0.707936507936508}
- {id: 1, label: LOWBODY, length: 0.09126322669154116, volume: 0.2079634464751958,
  height: 0.6719887955182072}
- {id: 2, label: LEG_B, length: 0.24553330296452902, volume: 0.23328981723237596,
  height: 0.2758503401360544}
- {id: 3, label: BODY, length: 0.01680379479132917, volume: 0.012010443864229763,
  height: 0.8126984126984127}
- {id: 4, label: HEAD, length: 0.07341012890390208, volume: 0.11057441253263706, height: 0.9142857142857144}
- {id: 5, label: LEG_A, length: 0.24983627657719878, volume: 0.23942558746736292,
  height: 0.26530612244897955}
- {id: 6, label: ARM_A, length: 0.15552751775520077, volume: 0.08198433420365535,
  height: 0.6558095238095238}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 6]
