id: syn-3918
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2310
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2310
nodes:
- {id: 0, label: ARM_A, length: 0.13651035522996255, volume: 0.09674081738230728,
  height: 0.6933333333333334}
- {id: 1, label: HEAD, length: 0.07973419007999048, volume: 0.14226590791515778, height: 0.92}
- {id: 2, label: BODY, length: 0.03724991851855642, volume: 0.03272115882048628, height: 0.8059259259259259}
- {id: 3, label: LOWBODY, length: 0.10490118470467982, volume: 0.2637092602172788,
  height: 0.6404678362573099}
- {id: 4, label: LEG_A, length: 0.24526661881138917, volume: 0.1800310398344542, height: 0.23636363636363633}
- {id: 5, label: ARM_B, length: 0.14023421748745674, volume: 0.10230212105535437,
  height: 0.7177777777777777}
- {id: 6, label: LEG_B, length: 0.25610351516796487, volume: 0.1822296947749612, height: 0.25079365079365085}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
