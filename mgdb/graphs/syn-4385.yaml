id: syn-4385
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1170
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1170
nodes:
- {id: 0, label: ARM_A, length: 0.17463500825754105, volume: 0.1230123393970233, height: 0.7928571428571428}
- {id: 1, label: HEAD, length: 0.09191797958933055, volume: 0.11347156850273503, height: 0.8055555555555555}
- {id: 2, label: LEG_A, length: 0.1879212540207604, volume: 0.12873680193359624, height: 0.18956228956228957}
- {id: 3, label: BODY_LEGS, length: 0.1554000229056221, volume: 0.4152143493194251,
  height: 0.5277777777777778}
- {id: 4, label: UNLABELED, length: 0.021629343182621975, volume: 0.008777509222745198,
  height: 0.7055555555555556}
- {id: 5, label: ARM_B, length: 0.17927489989716186, volume: 0.08879277445617607,
  height: 0.8511111111111109}
- {id: 6, label: LEG_B, length: 0.1892214921469621, volume: 0.12199465716829921, height: 0.1737654320987654}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
