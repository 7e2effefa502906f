id: syn-4501
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2895
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2895
nodes:
- {id: 0, label: BODY_LEGS, length: 0.21894015677695697, volume: 0.16190075693860384,
  height: 0.11764705882352941}
- {id: 1, label: BODY_LEGS, length: 0.2626046945458583, volume: 0.448444070647603,
  height: 0.5574229691876752}
- {id: 2, label: BODY, length: 0.030738706022802556, volume: 0.018334735071488646,
  height: 0.849673202614379}
- {id: 3, label: ARM_A, length: 0.210633276559848, volume: 0.11757779646761983, height: 0.6689291101055808}
- {id: 4, label: ARM_B, length: 0.17330393712309966, volume: 0.09369217830109335,
  height: 0.7033924680983504}
- {id: 5, label: HEAD, length: 0.10377922897143455, volume: 0.16005046257359123, height: 0.9318394024276379}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
