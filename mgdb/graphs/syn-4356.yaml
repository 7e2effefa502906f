id: syn-4356
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 300
nodes:
- {id: 0, label: LEG_B, length: 0.21406007897534624, volume: 0.15225048923679063,
  height: 0.20710059171597625}
- {id: 1, label: ARM_B, length: 0.15633133206145436, volume: 0.09315068493150686,
  height: 0.8312820512820511}
- {id: 2, label: BODY_LEGS, length: 0.14546761705640399, volume: 0.3900848010437052,
  height: 0.6217948717948718}
- {id: 3, label: UNLABELED, length: 0.012297663427077013, volume: 0.007697325505544684,
  height: 0.8076923076923077}
- {id: 4, label: HEAD, length: 0.08036097520874108, volume: 0.11154598825831703, height: 0.9102564102564101}
- {id: 5, label: LEG_A, length: 0.21385082333944377, volume: 0.15107632093933465,
  height: 0.21255060728744937}
- {id: 6, label: ARM_A, length: 0.17763150993153337, volume: 0.09419439008480104,
  height: 0.7727674624226347}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
