id: syn-4502
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 195
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09918410333242236, volume: 0.1648286392941975,
  height: 0.9057971014492754}
- {id: 1, label: BODY_LEGS, length: 0.1480484304025799, volume: 0.3130302002035969,
  height: 0.6666666666666667}
- {id: 2, label: ARM_A, length: 0.2223369303654697, volume: 0.12470308788598575, height: 0.7624223602484472}
- {id: 3, label: LEG_A, length: 0.29316119666377316, volume: 0.2166610111978283, height: 0.24130434782608698}
- {id: 4, label: LEG_B, length: 0.23726933923575483, volume: 0.18077706141839162,
  height: 0.31042543244506776}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
