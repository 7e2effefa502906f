id: syn-4143
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_B, length: 0.18637233205958129, volume: 0.11175693527080582,
  height: 0.7869484316852738}
- {id: 1, label: BODY_LEGS, length: 0.13004532784416967, volume: 0.3619550858652576,
  height: 0.6056140350877192}
- {id: 2, label: BODY, length: 0.018678309634611073, volume: 0.017569352708058126,
  height: 0.7909356725146198}
- {id: 3, label: HEAD, length: 0.07600798297812203, volume: 0.1095112285336856, height: 0.9076023391812864}
- {id: 4, label: LEG_B, length: 0.18611339240610933, volume: 0.1583883751651255, height: 0.22481203007518796}
- {id: 5, label: LEG_A, length: 0.21437960332193315, volume: 0.1562747688243065, height: 0.22403982930298721}
- {id: 6, label: ARM_A, length: 0.18840305175547342, volume: 0.08454425363276091,
  height: 0.9032346491228069}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
