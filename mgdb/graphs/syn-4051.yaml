id: syn-4051
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1800
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1800
nodes:
- {id: 0, label: UNLABELED, length: 0.02319565320395446, volume: 0.0009419521959260569,
  height: 0.975378787878788}
- {id: 1, label: ARM_B, length: 0.17188444291329952, volume: 0.09949370069468975,
  height: 0.7070707070707071}
- {id: 2, label: LEG_A, length: 0.19919378538246466, volume: 0.12692805840103616,
  height: 0.10953282828282833}
- {id: 3, label: LEG_A, length: 0.04532001812529903, volume: 0.03850229600847757,
  height: 0.26278409090909094}
- {id: 4, label: BODY_LEGS, length: 0.14731193813566054, volume: 0.4376545390321442,
  height: 0.24873737373737373}
- {id: 5, label: UNLABELED, length: 0.013979431111133134, volume: 0.008830801836806783,
  height: 0.5252525252525253}
- {id: 6, label: HEAD, length: 0.06982795936148552, volume: 0.1002001648416343, height: 0.7148268398268398}
- {id: 7, label: LEG_B, length: 0.1721358599788975, volume: 0.1103261509478394, height: 0.14169034090909094}
- {id: 8, label: ARM_A, length: 0.1571509117878057, volume: 0.0771223360414459, height: 0.750280583613917}
edges:
- [0, 1]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
