id: syn-4220
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 570
nodes:
- {id: 0, label: ARM_A, length: 0.20443821187895092, volume: 0.12190883571715011,
  height: 0.7659489633173843}
- {id: 1, label: LEG_A, length: 0.24893120533349158, volume: 0.2503675979147173, height: 0.28299441786283897}
- {id: 2, label: BODY, length: 0.01795695700309895, volume: 0.01096110145702446, height: 0.7982456140350875}
- {id: 3, label: HEAD, length: 0.07212029456160293, volume: 0.1086753107873279, height: 0.9078947368421052}
- {id: 4, label: LOWBODY, length: 0.079592594820899, volume: 0.16521855366929553,
  height: 0.6713450292397659}
- {id: 5, label: LEG_B, length: 0.23424118888032777, volume: 0.22737601924876352,
  height: 0.3108813700918964}
- {id: 6, label: ARM_B, length: 0.14271954752162894, volume: 0.11549258120572116,
  height: 0.8026315789473684}
edges:
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
- [4, 6]
