id: syn-4335
topology: ARM*2+BODY_LEGS+HEAD_BODY_UPARMS/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 810
nodes:
- {id: 0, label: BODY_LEGS, length: 0.2490869402365706, volume: 0.4948308870453096,
  height: 0.5271487703920136}
- {id: 1, label: ARM_A, length: 0.14008803083943955, volume: 0.0881940012763242, height: 0.7119164619164621}
- {id: 2, label: ARM_B, length: 0.12761305856079433, volume: 0.07811104020421189,
  height: 0.733704292527822}
- {id: 3, label: BODY_LEGS, length: 0.3356128008398146, volume: 0.14358647096362478,
  height: 0.10751317355090942}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.11459621723673022, volume: 0.19425654116145505,
  height: 0.897804054054054}
- {id: 5, label: UNLABELED, length: 0.03300295228665066, volume: 0.0010210593490746652,
  height: 0.6486486486486487}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 4]
- [2, 5]
