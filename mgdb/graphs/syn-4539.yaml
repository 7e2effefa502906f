id: syn-4539
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 375
nodes:
- {id: 0, label: UNLABELED, length: 0.029024147907107247, volume: 0.0012316354359109705,
  height: 0.6938271604938271}
- {id: 1, label: UNLABELED, length: 0.024414402214035926, volume: 0.00149555731503475,
  height: 0.7012345679012345}
- {id: 2, label: UNLABELED, length: 0.013814309621308508, volume: 0.0015835312747426765,
  height: 0.7078189300411523}
- {id: 3, label: ARM_B, length: 0.17789559624608972, volume: 0.11823700184745316,
  height: 0.7340534979423867}
- {id: 4, label: LEG_B, length: 0.18139298662000886, volume: 0.161520190023753, height: 0.20370370370370372}
- {id: 5, label: BODY_LEGS, length: 0.124832029950471, volume: 0.3408990938682151,
  height: 0.5435677223116836}
- {id: 6, label: LEG_A, length: 0.17668704627706, volume: 0.14216591888800917, height: 0.2440329218106996}
- {id: 7, label: BODY, length: 0.024362198416225403, volume: 0.03255036509193279,
  height: 0.7152263374485597}
- {id: 8, label: HEAD, length: 0.060605382106536494, volume: 0.11155098090965077,
  height: 0.8086419753086419}
- {id: 9, label: ARM_A, length: 0.18697190064115685, volume: 0.0887657253452978, height: 0.8671775223499362}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [2, 3]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
