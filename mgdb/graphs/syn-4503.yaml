id: syn-4503
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3255
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3255
nodes:
- {id: 0, label: LEG_B, length: 0.2689630879128769, volume: 0.19514504605319788, height: 0.2948412698412698}
- {id: 1, label: BODY_LEGS, length: 0.1336357266380089, volume: 0.3045536713437204,
  height: 0.7916666666666666}
- {id: 2, label: LEG_A, length: 0.21193670742190554, volume: 0.17965051218042524,
  height: 0.4372222222222221}
- {id: 3, label: ARM_A, length: 0.16928642946777434, volume: 0.13755702849272616,
  height: 0.87536231884058}
- {id: 4, label: HEAD_UPARM, length: 0.2161780485594344, volume: 0.18309374192993028,
  height: 0.9333333333333331}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
