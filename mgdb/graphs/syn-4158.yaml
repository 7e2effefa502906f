id: syn-4158
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 570
nodes:
- {id: 0, label: ARM_B, length: 0.1827986256303563, volume: 0.08135320177204994, height: 0.8494117647058824}
- {id: 1, label: LEG_B, length: 0.20210223560409526, volume: 0.1546516310914217, height: 0.2526126126126126}
- {id: 2, label: BODY, length: 0.021866616140131738, volume: 0.03289032084843604,
  height: 0.7999999999999999}
- {id: 3, label: HEAD, length: 0.06936878727900561, volume: 0.11102161363941469, height: 0.9133333333333332}
- {id: 4, label: LEG_A, length: 0.1999898285455993, volume: 0.16109544905356424, height: 0.21}
- {id: 5, label: BODY_LEGS, length: 0.12847419289734452, volume: 0.3573634044838233,
  height: 0.62}
- {id: 6, label: ARM_A, length: 0.1953997139034673, volume: 0.1016243791112901, height: 0.7833333333333332}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
