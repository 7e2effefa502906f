id: syn-4596
topology: HEAD_BODY_ARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2085
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2085
nodes:
- {id: 0, label: LOWARM_B, length: 0.047735136966056156, volume: 0.07207465900933238,
  height: 0.6161081716637273}
- {id: 1, label: LEG_B, length: 0.3254454029955118, volume: 0.2577889447236181, height: 0.27889231824417016}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.1885187643489627, volume: 0.3493898061737258,
  height: 0.8271604938271605}
- {id: 3, label: LOWARM_A, length: 0.12010894414681043, volume: 0.09985642498205313,
  height: 0.6018518518518519}
- {id: 4, label: LEG_A, length: 0.31819175154265894, volume: 0.22089016511127063,
  height: 0.27269673301419334}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 4]
- [2, 3]
