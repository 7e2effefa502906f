id: syn-4423
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2580
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2580
nodes:
- {id: 0, label: ARM_A, length: 0.13215114100422842, volume: 0.09973333333333333,
  height: 0.6505681818181817}
- {id: 1, label: LOWBODY, length: 0.0809375708628741, volume: 0.1896, height: 0.63125}
- {id: 2, label: BODY, length: 0.02776635143277032, volume: 0.0336, height: 0.7499999999999999}
- {id: 3, label: HEAD, length: 0.07576789972935799, volume: 0.12306666666666666, height: 0.8562500000000001}
- {id: 4, label: LEG_A, length: 0.24429365386835608, volume: 0.24066666666666667,
  height: 0.25265957446808496}
- {id: 5, label: ARM_B, length: 0.190268679436527, volume: 0.06933333333333333, height: 0.8790322580645161}
- {id: 6, label: LEG_B, length: 0.24881470366588604, volume: 0.244, height: 0.2633333333333332}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
