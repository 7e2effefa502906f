id: syn-3827
topology: ARM*2+BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2370
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2370
nodes:
- {id: 0, label: ARM_B, length: 0.11835584516076741, volume: 0.1026635634859064, height: 0.6860129776496036}
- {id: 1, label: LEG_B, length: 0.2713475212694123, volume: 0.2375226273597104, height: 0.27610997765471673}
- {id: 2, label: BODY, length: 0.10740049352002908, volume: 0.1900698215671063, height: 0.8892022562449636}
- {id: 3, label: LOWBODY, length: 0.07427311186710359, volume: 0.14209981898112234,
  height: 0.6653348554033486}
- {id: 4, label: LEG_A, length: 0.2816251268413956, volume: 0.23403154900439618, height: 0.263285728164772}
- {id: 5, label: ARM_A, length: 0.14699790134129176, volume: 0.09361261960175848,
  height: 0.6914954337899543}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
