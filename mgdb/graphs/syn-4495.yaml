id: syn-4495
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1815
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1815
nodes:
- {id: 0, label: BODY_LEGS, length: 0.33008300868031454, volume: 0.21419068736141908,
  height: 0.14667565139263253}
- {id: 1, label: BODY_LEGS, length: 0.19187750560532427, volume: 0.44567627494456763,
  height: 0.482390873015873}
- {id: 2, label: ARM_B, length: 0.19646055681449603, volume: 0.09667405764966741,
  height: 0.8344155844155844}
- {id: 3, label: BODY, length: 0.015400594349503792, volume: 0.013658536585365854,
  height: 0.6891534391534392}
- {id: 4, label: HEAD, length: 0.09002059979492295, volume: 0.1188470066518847, height: 0.7857142857142858}
- {id: 5, label: ARM_A, length: 0.17615773475543858, volume: 0.11095343680709534,
  height: 0.79584017515052}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
