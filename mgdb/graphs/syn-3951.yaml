id: syn-3951
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3300
nodes:
- {id: 0, label: BODY_LEGS, length: 0.39580081087092517, volume: 0.1994577846630519,
  height: 0.1522435897435897}
- {id: 1, label: BODY_LEGS, length: 0.19885733315838708, volume: 0.4533953008004131,
  height: 0.5576923076923075}
- {id: 2, label: ARM_B, length: 0.1628709191260739, volume: 0.10637748515362769, height: 0.745982905982906}
- {id: 3, label: BODY, length: 0.022342352492822463, volume: 0.018590240123934936,
  height: 0.7841880341880342}
- {id: 4, label: HEAD_UPARM, length: 0.10177242407322666, volume: 0.143428866511748,
  height: 0.9035790598290598}
- {id: 5, label: ARM_A, length: 0.1183561602785646, volume: 0.07875032274722438, height: 0.6711538461538462}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
