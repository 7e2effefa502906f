id: syn-4617
topology: BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3525
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3525
nodes:
- {id: 0, label: LEG_B, length: 0.08939107499551964, volume: 0.08871255986846807,
  height: 0.5139149468417762}
- {id: 1, label: LEG_A, length: 0.26659566010066843, volume: 0.18357280720566158,
  height: 0.2895159765551144}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.21627870125769946, volume: 0.4081063692901565,
  height: 0.779150620453573}
- {id: 3, label: LEG_A, length: 0.26287121367637384, volume: 0.1976553005933233, height: 0.2570921985815603}
- {id: 4, label: BODY_ARM, length: 0.1648633499697385, volume: 0.12195296304239044,
  height: 0.5842649051490515}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
