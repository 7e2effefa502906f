id: syn-3854
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 390
nodes:
- {id: 0, label: LEG_A, length: 0.23204494984661933, volume: 0.20981611324249239,
  height: 0.2826291079812206}
- {id: 1, label: BODY, length: 0.09941389766996889, volume: 0.2711998941658949, height: 0.6976232394366199}
- {id: 2, label: LEG_B, length: 0.046687758250067914, volume: 0.08109538298716762,
  height: 0.5571205007824725}
- {id: 3, label: LEG_A, length: 0.03319153454568389, volume: 0.011509458923137981,
  height: 0.4788732394366197}
- {id: 4, label: LEG_B, length: 0.15002334207107845, volume: 0.09935176610662787,
  height: 0.3470824949698189}
- {id: 5, label: ARM_B, length: 0.1728738998177493, volume: 0.10107157031353353, height: 0.7429577464788732}
- {id: 6, label: ARM_A, length: 0.17721534766064487, volume: 0.10861225029765842,
  height: 0.8038525269262636}
- {id: 7, label: HEAD, length: 0.08854927013818752, volume: 0.11734356396348723, height: 0.9036091549295776}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
- [5, 7]
- [6, 7]
