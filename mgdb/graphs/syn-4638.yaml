id: syn-4638
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 285
nodes:
- {id: 0, label: LEG_B, length: 0.26944367980805795, volume: 0.2213296610817841, height: 0.2894110648423558}
- {id: 1, label: ARM_A, length: 0.17151839919841183, volume: 0.09899778134802234,
  height: 0.6571294559099436}
- {id: 2, label: BODY_ARM, length: 0.09615261543256887, volume: 0.19409379542498661,
  height: 0.6219512195121951}
- {id: 3, label: LEG_A, length: 0.3068103423477966, volume: 0.23280544717313134, height: 0.24597820446289567}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.15607496321316486, volume: 0.25277331497207556,
  height: 0.8597560975609756}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
