id: syn-2977
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.23274660260437813, volume: 0.11214184184933045,
  height: 0.7537080405932867}
- {id: 1, label: LEG_B, length: 0.200554732746602, volume: 0.21246352958779083, height: 0.24417601380500428}
- {id: 2, label: LEG_A, length: 0.21284084958381794, volume: 0.32714894890401736,
  height: 0.2862206468763846}
- {id: 3, label: LOWBODY, length: 0.05770686924500072, volume: 0.12336350714446025,
  height: 0.5737704918032788}
- {id: 4, label: BODY, length: 0.02560322699138253, volume: 0.024014363731577767,
  height: 0.6967213114754097}
- {id: 5, label: HEAD, length: 0.08960269500030192, volume: 0.12014662975985636, height: 0.8688524590163933}
- {id: 6, label: ARM_A, length: 0.18094502382851674, volume: 0.08072117902296701,
  height: 0.8746694870438921}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
