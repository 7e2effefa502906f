id: syn-3815
topology: HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1980
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1980
nodes:
- {id: 0, label: LEG_A, length: 0.3147040679020227, volume: 0.19788119561104803, height: 0.2675968992248062}
- {id: 1, label: LOWARM_A, length: 0.12384433560603074, volume: 0.0920670954723168,
  height: 0.591111111111111}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.2621053762607564, volume: 0.46840711312902,
  height: 0.7854901960784314}
- {id: 3, label: LEG_B, length: 0.29934622023119023, volume: 0.24164459578761507,
  height: 0.28761904761904755}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
