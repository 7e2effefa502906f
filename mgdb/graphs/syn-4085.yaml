id: syn-4085
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 180
nodes:
- {id: 0, label: BODY_LEGS, length: 0.6322499433381267, volume: 0.7531584062196308,
  height: 0.3860618014464168}
- {id: 1, label: HEAD_UPARM, length: 0.13497127221035504, volume: 0.14978134110787175,
  height: 0.9033119658119658}
- {id: 2, label: ARM_A, length: 0.23277878445151828, volume: 0.09706025267249759,
  height: 0.6780007432181345}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
