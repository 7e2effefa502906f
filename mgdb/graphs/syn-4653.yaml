id: syn-4653
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 105
nodes:
- {id: 0, label: LEG_B, length: 0.2037004450769659, volume: 0.1720390630736471, height: 0.23088473088473083}
- {id: 1, label: ARM_B, length: 0.19135391858908216, volume: 0.11777663558264188,
  height: 0.7115384615384615}
- {id: 2, label: LEG_A, length: 0.19570550792106306, volume: 0.19083633159556504,
  height: 0.23088473088473083}
- {id: 3, label: BODY_LEGS, length: 0.1175919167165507, volume: 0.30428078419854615,
  height: 0.6152917131177998}
- {id: 4, label: HEAD, length: 0.08884085349915093, volume: 0.12210881856230266, height: 0.8842780026990552}
- {id: 5, label: ARM_A, length: 0.14990988726667587, volume: 0.0895073059696013, height: 0.7053846153846154}
- {id: 6, label: UNLABELED, length: 0.018768974062362453, volume: 0.0010279756222923856,
  height: 0.5448717948717947}
- {id: 7, label: UNLABELED, length: 0.03412849686814893, volume: 0.00242308539540348,
  height: 0.5256410256410257}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
