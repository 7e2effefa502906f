id: syn-4437
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2730
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2730
nodes:
- {id: 0, label: ARM_A, length: 0.14740692494612595, volume: 0.09944892989875688,
  height: 0.7476923076923075}
- {id: 1, label: BODY_LEGS, length: 0.1428834029212804, volume: 0.38459566833269254,
  height: 0.6283634061411839}
- {id: 2, label: HEAD, length: 0.07901043225264015, volume: 0.11021402024862233, height: 0.9094017094017094}
- {id: 3, label: ARM_B, length: 0.17549110828212683, volume: 0.09791105984877611,
  height: 0.8154761904761905}
- {id: 4, label: LEG_A, length: 0.22081357584911124, volume: 0.14840445982314493,
  height: 0.20721016874863024}
- {id: 5, label: LEG_B, length: 0.23439455574871523, volume: 0.1594258618480072, height: 0.20202991452991456}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
