id: syn-3939
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2940
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2940
nodes:
- {id: 0, label: BODY_LEGS, length: 0.12168468114661951, volume: 0.08691910499139416,
  height: 0.06687675070028014}
- {id: 1, label: LEG_B, length: 0.03788732340497553, volume: 0.01942463732480944,
  height: 0.1773809523809524}
- {id: 2, label: LEG_A, length: 0.046434536316199745, volume: 0.03479223014507008,
  height: 0.1768707482993197}
- {id: 3, label: BODY_LEGS, length: 0.2747705350875009, volume: 0.5432751413818541,
  height: 0.5798490127758421}
- {id: 4, label: ARM_A, length: 0.1940643269206058, volume: 0.10290140152446522, height: 0.7358374384236454}
- {id: 5, label: ARM_B, length: 0.21747110343765444, volume: 0.09220555692156382,
  height: 0.6988095238095239}
- {id: 6, label: HEAD, length: 0.10768749368644406, volume: 0.12048192771084339, height: 0.9380952380952382}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
