id: syn-3975
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4170
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4170
nodes:
- {id: 0, label: LEG_B, length: 0.24131824078554592, volume: 0.24763601480060296,
  height: 0.25278706800445916}
- {id: 1, label: LEG_A, length: 0.24703742536785692, volume: 0.24914348362340688,
  height: 0.246317512274959}
- {id: 2, label: LOWBODY, length: 0.07366721060572483, volume: 0.19460052076195697,
  height: 0.6346153846153846}
- {id: 3, label: BODY, length: 0.0184123231412033, volume: 0.026860353569960256, height: 0.7499999999999999}
- {id: 4, label: HEAD, length: 0.08679336011988237, volume: 0.12046046320405646, height: 0.8653846153846153}
- {id: 5, label: ARM_A, length: 0.14680316668227172, volume: 0.05933945457037138,
  height: 0.8643162393162394}
- {id: 6, label: ARM_B, length: 0.18596827329751495, volume: 0.10195970946964505,
  height: 0.8538461538461538}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
