id: syn-4351
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_B, length: 0.15110746825559132, volume: 0.08195211786372007,
  height: 0.8543610547667343}
- {id: 1, label: BODY, length: 0.017954810209842152, volume: 0.023283346487766376,
  height: 0.7352941176470589}
- {id: 2, label: HEAD, length: 0.07461651383866319, volume: 0.1148382004735596, height: 0.8352941176470589}
- {id: 3, label: LEG_B, length: 0.22427179293211708, volume: 0.16101026045777428,
  height: 0.1916786226685796}
- {id: 4, label: BODY_LEGS, length: 0.1326233013046414, volume: 0.35845830044725074,
  height: 0.5705882352941177}
- {id: 5, label: ARM_A, length: 0.18474917241708885, volume: 0.1026045777426993, height: 0.8452762923351159}
- {id: 6, label: LEG_A, length: 0.2146769410420561, volume: 0.15785319652722968, height: 0.19179206566347468}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
