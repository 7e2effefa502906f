id: syn-4394
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1440
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1440
nodes:
- {id: 0, label: BODY_LEGS, length: 0.1425064839636469, volume: 0.38849013073570887,
  height: 0.6343101343101344}
- {id: 1, label: UNLABELED, length: 0.012520778710450578, volume: 0.007177646757241733,
  height: 0.8205128205128205}
- {id: 2, label: HEAD, length: 0.0768645400618218, volume: 0.10753652909510382, height: 0.9166666666666664}
- {id: 3, label: ARM_A, length: 0.1799718353806025, volume: 0.10663932325044861, height: 0.841025641025641}
- {id: 4, label: ARM_B, length: 0.16303934296409256, volume: 0.09356575237118687,
  height: 0.904102564102564}
- {id: 5, label: LEG_A, length: 0.21100602903741686, volume: 0.1423993847731351, height: 0.20819636204251582}
- {id: 6, label: LEG_B, length: 0.2140909898819688, volume: 0.1541912330171751, height: 0.2187157571772956}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [5, 6]
