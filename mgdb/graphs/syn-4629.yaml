id: syn-4629
topology: ARM+BODY_ARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1185
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1185
nodes:
- {id: 0, label: ARM_A, length: 0.16584700377136094, volume: 0.07439874129017758,
  height: 0.909306742640076}
- {id: 1, label: HEAD, length: 0.06814668294657829, volume: 0.10908818461077396, height: 0.925925925925926}
- {id: 2, label: BODY_ARM, length: 0.14139792672591378, volume: 0.31849853899752756,
  height: 0.7588851477740366}
- {id: 3, label: LEG_B, length: 0.33681597721533246, volume: 0.2609575185434929, height: 0.314181703070592}
- {id: 4, label: LEG_A, length: 0.2877924093408146, volume: 0.23705701655802805, height: 0.5394604481024236}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
