id: syn-4097
topology: ARM+BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 180
nodes:
- {id: 0, label: LOWARM_B, length: 0.11991817461656176, volume: 0.10045552625269719,
  height: 0.575892857142857}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.18926165223225905, volume: 0.34572045073123947,
  height: 0.830928330928331}
- {id: 2, label: BODY, length: 0.039439016556716916, volume: 0.036921601534404214,
  height: 0.617965367965368}
- {id: 3, label: LEG_B, length: 0.20373455337594223, volume: 0.09338288180292495,
  height: 0.15808329601433047}
- {id: 4, label: ARM_A, length: 0.05732398939138174, volume: 0.07971709422200911,
  height: 0.6777597402597404}
- {id: 5, label: BODY_LEGS, length: 0.1278195361051928, volume: 0.2148165907456245,
  height: 0.461038961038961}
- {id: 6, label: LEG_A, length: 0.21903767469090216, volume: 0.08187485015583792,
  height: 0.1724137931034483}
- {id: 7, label: LOWARM_A, length: 0.043465403031043286, volume: 0.04711100455526252,
  height: 0.5844155844155844}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 5]
- [3, 6]
- [5, 6]
- [5, 7]
