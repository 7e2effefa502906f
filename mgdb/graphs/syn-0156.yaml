id: syn-0156
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17633871102133555, volume: 0.09573327615780446,
  height: 0.8285714285714284}
- {id: 1, label: LEG_B, length: 0.24350816131235373, volume: 0.2610420240137222, height: 0.23185941043083896}
- {id: 2, label: BODY, length: 0.07163605030704215, volume: 0.1850343053173242, height: 0.582232893157263}
- {id: 3, label: HEAD, length: 0.07937759237701082, volume: 0.11320754716981131, height: 0.7698412698412699}
- {id: 4, label: LEG_A, length: 0.24350816131235373, volume: 0.2501072041166381, height: 0.23185941043083896}
- {id: 5, label: ARM_A, length: 0.18563132366990398, volume: 0.09487564322469984,
  height: 0.8324829931972788}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
