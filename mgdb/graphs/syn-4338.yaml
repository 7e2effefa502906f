id: syn-4338
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 900
nodes:
- {id: 0, label: UNLABELED, length: 0.033490935616031545, volume: 0.0012274456855284157,
  height: 0.5744444444444444}
- {id: 1, label: ARM_A, length: 0.14915586223357494, volume: 0.060635816865103734,
  height: 0.7075111111111111}
- {id: 2, label: BODY_LEGS, length: 0.44372723869976055, volume: 0.6526328709954585,
  height: 0.3676888888888888}
- {id: 3, label: ARM_B, length: 0.06484695414301711, volume: 0.060022094022339524,
  height: 0.8376666666666667}
- {id: 4, label: ARM_A, length: 0.19190435541788248, volume: 0.07597888793420893,
  height: 0.6623768115942029}
- {id: 5, label: HEAD_UPARM, length: 0.11687465388973352, volume: 0.14950288449736102,
  height: 0.8988333333333332}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
