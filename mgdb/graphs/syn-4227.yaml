id: syn-4227
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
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
- {id: 0, label: ARM_A, length: 0.130752982133239, volume: 0.07144689584402258, height: 0.7826617826617827}
- {id: 1, label: HEAD, length: 0.08231421314747021, volume: 0.10659312467932273, height: 0.9166666666666669}
- {id: 2, label: BODY, length: 0.02506338610342533, volume: 0.02116469984607491, height: 0.8100961538461537}
- {id: 3, label: ARM_B, length: 0.2194366177514767, volume: 0.15135967162647512, height: 0.8156565656565655}
- {id: 4, label: BODY_LEGS, length: 0.14326984404170529, volume: 0.3563365828630067,
  height: 0.6091798159105851}
- {id: 5, label: LEG_A, length: 0.2048619158219906, volume: 0.14071318624935863, height: 0.21819291819291817}
- {id: 6, label: LEG_B, length: 0.19430104100069295, volume: 0.15238583889173937,
  height: 0.2520180436847102}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
