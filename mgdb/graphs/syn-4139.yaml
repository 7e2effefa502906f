id: syn-4139
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 390
nodes:
- {id: 0, label: LEG_A, length: 0.22742212880984464, volume: 0.175639213670821, height: 0.24231924231924232}
- {id: 1, label: ARM_A, length: 0.18312690434669976, volume: 0.10600025697031992,
  height: 0.8610421836228288}
- {id: 2, label: BODY, length: 0.11975660427512803, volume: 0.3377874855454195, height: 0.6086182336182335}
- {id: 3, label: LEG_B, length: 0.2086821621506856, volume: 0.17422587691121674, height: 0.2072101687486303}
- {id: 4, label: UNLABELED, length: 0.014952901489718727, volume: 0.008608505717589619,
  height: 0.7706552706552705}
- {id: 5, label: HEAD, length: 0.06947209154412479, volume: 0.10689965309006809, height: 0.8646723646723646}
- {id: 6, label: ARM_B, length: 0.17658720738379843, volume: 0.09083900809456508,
  height: 0.8696581196581197}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
