id: syn-4370
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 990
nodes:
- {id: 0, label: ARM_A, length: 0.13074186699291931, volume: 0.10262845066701888,
  height: 0.7003174603174603}
- {id: 1, label: UNLABELED, length: 0.012593928088266, volume: 0.0066041474045700705,
  height: 0.7866666666666666}
- {id: 2, label: HEAD, length: 0.08295930456278025, volume: 0.1228371417250033, height: 0.9}
- {id: 3, label: ARM_B, length: 0.17416935476881112, volume: 0.10553427552502971,
  height: 0.7002298850574712}
- {id: 4, label: BODY, length: 0.08890510824842304, volume: 0.1883502839783384, height: 0.6727777777777778}
- {id: 5, label: LEG_A, length: 0.27209240427840053, volume: 0.23827763835688812,
  height: 0.26398148148148143}
- {id: 6, label: LEG_B, length: 0.23853803306039975, volume: 0.2357680623431515, height: 0.2682469135802468}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [4, 5]
- [4, 6]
- [5, 6]
