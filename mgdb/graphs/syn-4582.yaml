id: syn-4582
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1275
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1275
nodes:
- {id: 0, label: ARM_A, length: 0.1720872138980325, volume: 0.08699759532806595, height: 0.7746138996138997}
- {id: 1, label: BODY, length: 0.014122752790781195, volume: 0.015029199587770523,
  height: 0.7972972972972973}
- {id: 2, label: HEAD, length: 0.07970484085731111, volume: 0.12229474407420128, height: 0.9054054054054054}
- {id: 3, label: LEG_A, length: 0.1979575141288133, volume: 0.13998625901751974, height: 0.19727080021197665}
- {id: 4, label: BODY_LEGS, length: 0.14984123296659788, volume: 0.38801099278598417,
  height: 0.6077744411077745}
- {id: 5, label: ARM_B, length: 0.19005742201967363, volume: 0.1086396427344555, height: 0.7815315315315315}
- {id: 6, label: LEG_B, length: 0.19622902333879041, volume: 0.13904156647200272,
  height: 0.1976682564917859}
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
