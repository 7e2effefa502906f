id: syn-4006
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 630
nodes:
- {id: 0, label: LEG_A, length: 0.234187969065342, volume: 0.2439057058665952, height: 0.3337631635503976}
- {id: 1, label: LEG_B, length: 0.02654545688199544, volume: 0.07473881596571122,
  height: 0.6646464646464646}
- {id: 2, label: LEG_A, length: 0.18217458207550039, volume: 0.16715778194481648,
  height: 0.390819964349376}
- {id: 3, label: LOWBODY, length: 0.05814865926687076, volume: 0.14465577283686043,
  height: 0.7542087542087541}
- {id: 4, label: LOWBODY, length: 0.06438145435606274, volume: 0.026654165550495577,
  height: 0.553030303030303}
- {id: 5, label: ARM_B, length: 0.16261803966162208, volume: 0.1000535762121618, height: 0.7238455988455987}
- {id: 6, label: BODY, length: 0.015159008492699199, volume: 0.022769890168765065,
  height: 0.8215488215488214}
- {id: 7, label: HEAD, length: 0.07653891936679957, volume: 0.13059201714438787, height: 0.9134199134199134}
- {id: 8, label: ARM_A, length: 0.15577825352914823, volume: 0.08840075006697025,
  height: 0.7512158623269732}
- {id: 9, label: UNLABELED, length: 0.024467657303959573, volume: 0.001071524243236003,
  height: 0.592171717171717}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
- [8, 9]
