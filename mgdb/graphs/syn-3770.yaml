id: syn-3770
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 630
nodes:
- {id: 0, label: LEG_B, length: 0.31011490351997667, volume: 0.23806484554506002,
  height: 0.28966926793013736}
- {id: 1, label: BODY_ARM, length: 0.09912546868377271, volume: 0.24789379627265767,
  height: 0.685363247863248}
- {id: 2, label: HEAD_UPARM, length: 0.10831081875286766, volume: 0.17092162369160072,
  height: 0.8910256410256407}
- {id: 3, label: LEG_A, length: 0.31207307244434096, volume: 0.24444728108246108,
  height: 0.2826877614111656}
- {id: 4, label: ARM_A, length: 0.17037573659904193, volume: 0.09867245340822059,
  height: 0.7184615384615385}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
