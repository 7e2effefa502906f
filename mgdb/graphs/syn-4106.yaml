id: syn-4106
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 720
nodes:
- {id: 0, label: HEAD, length: 0.08480202296666133, volume: 0.11711711711711711, height: 0.892941176470588}
- {id: 1, label: ARM_B, length: 0.18739790007963222, volume: 0.10983041865394806,
  height: 0.7239583333333334}
- {id: 2, label: ARM_A, length: 0.15988311610332723, volume: 0.09022257551669316,
  height: 0.7719444444444444}
- {id: 3, label: BODY, length: 0.09989663879964897, volume: 0.22813990461049286, height: 0.6536842105263158}
- {id: 4, label: LEG_B, length: 0.2316676086420584, volume: 0.19475357710651828, height: 0.2606349206349206}
- {id: 5, label: LEG_A, length: 0.2363527134086719, volume: 0.2599364069952305, height: 0.263030303030303}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
