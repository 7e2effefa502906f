id: syn-4204
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 90
nodes:
- {id: 0, label: LEG_B, length: 0.24947053513490156, volume: 0.24109071274298052,
  height: 0.31027966742252455}
- {id: 1, label: ARM_B, length: 0.1759448499217062, volume: 0.09773218142548595, height: 0.7542419266557199}
- {id: 2, label: LOWBODY, length: 0.07504200440848548, volume: 0.18075053995680343,
  height: 0.713064713064713}
- {id: 3, label: LEG_A, length: 0.24316365776109553, volume: 0.25256479481641464,
  height: 0.30988455988455976}
- {id: 4, label: HEAD, length: 0.07059624354625514, volume: 0.11082613390928724, height: 0.9461279461279459}
- {id: 5, label: BODY, length: 0.028638154516683525, volume: 0.042791576673866086,
  height: 0.8275132275132275}
- {id: 6, label: ARM_A, length: 0.15714455471087274, volume: 0.07424406047516198,
  height: 0.884731670445956}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [4, 5]
- [4, 6]
- [5, 6]
