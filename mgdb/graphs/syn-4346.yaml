id: syn-4346
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: '13_26:0'
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 0
nodes:
- {id: 0, label: ARM_B, length: 0.17480010790306982, volume: 0.09403872927477534,
  height: 0.8580808080808081}
- {id: 1, label: BODY_LEGS, length: 0.31189233880960876, volume: 0.16516896595367672,
  height: 0.1326754385964912}
- {id: 2, label: BODY, length: 0.015312517767002626, volume: 0.011390963169219085,
  height: 0.8013888888888888}
- {id: 3, label: HEAD, length: 0.07984002614493128, volume: 0.10732818630553094, height: 0.9119444444444444}
- {id: 4, label: BODY_LEGS, length: 0.20506838541939384, volume: 0.5205670168333122,
  height: 0.5437499999999998}
- {id: 5, label: ARM_A, length: 0.2130866239559935, volume: 0.10150613846348562, height: 0.8453947368421051}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
