id: syn-4395
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1470
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1470
nodes:
- {id: 0, label: ARM_B, length: 0.18685446670620703, volume: 0.11285714285714286,
  height: 0.8513289036544851}
- {id: 1, label: BODY, length: 0.014959449834247579, volume: 0.014415584415584416,
  height: 0.7209302325581396}
- {id: 2, label: ARM_A, length: 0.15280322003159938, volume: 0.08285714285714287,
  height: 0.8072450805008944}
- {id: 3, label: BODY_LEGS, length: 0.13860252380336993, volume: 0.37805194805194803,
  height: 0.5523255813953489}
- {id: 4, label: HEAD, length: 0.0755088096759609, volume: 0.11935064935064935, height: 0.8197674418604651}
- {id: 5, label: LEG_B, length: 0.20147765235930623, volume: 0.15753246753246752,
  height: 0.19282945736434112}
- {id: 6, label: LEG_A, length: 0.20262008811283835, volume: 0.13415584415584414,
  height: 0.17740011926058433}
- {id: 7, label: UNLABELED, length: 0.027173789476470558, volume: 0.0007792207792207792,
  height: 0.9883720930232557}
edges:
- [0, 1]
- [0, 3]
- [0, 7]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
