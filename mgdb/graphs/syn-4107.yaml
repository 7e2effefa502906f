id: syn-4107
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 540
nodes:
- {id: 0, label: ARM_B, length: 0.20165667906694634, volume: 0.10624100484103101,
  height: 0.7268518518518519}
- {id: 1, label: HEAD, length: 0.0887181795937228, volume: 0.1105586811461468, height: 0.9083994708994708}
- {id: 2, label: BODY_LEGS, length: 0.20205211371431708, volume: 0.5140651576606046,
  height: 0.5630787037037037}
- {id: 3, label: LEG_B, length: 0.15887794481025522, volume: 0.09760565223079942,
  height: 0.1554916985951469}
- {id: 4, label: ARM_A, length: 0.2084184033563492, volume: 0.08530681669501505, height: 0.8757233796296297}
- {id: 5, label: LEG_A, length: 0.14027667945840933, volume: 0.08622268742640324,
  height: 0.1955467372134039}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
