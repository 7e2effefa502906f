id: syn-4193
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 450
nodes:
- {id: 0, label: ARM_A, length: 0.23183117253302835, volume: 0.10158446204957833,
  height: 0.72125}
- {id: 1, label: BODY, length: 0.024984568239933263, volume: 0.029900332225913623,
  height: 0.7933333333333333}
- {id: 2, label: BODY_LEGS, length: 0.3789628569396336, volume: 0.6383848709430104,
  height: 0.3999999999999999}
- {id: 3, label: HEAD, length: 0.0903009628922246, volume: 0.103117812420138, height: 0.9066666666666664}
- {id: 4, label: ARM_B, length: 0.18810040535834793, volume: 0.08241758241758242,
  height: 0.7875862068965516}
- {id: 5, label: LEG_A, length: 0.03147844204068833, volume: 0.020828009200102224,
  height: 0.006666666666666668}
- {id: 6, label: LEG_B, length: 0.05434159199614391, volume: 0.02376693074367493,
  height: 0.01185185185185185}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
