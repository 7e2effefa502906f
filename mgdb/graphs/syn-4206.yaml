id: syn-4206
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 150
nodes:
- {id: 0, label: HEAD, length: 0.07643108417750065, volume: 0.12341040462427746, height: 0.26054852320675104}
- {id: 1, label: ARM_A, length: 0.1602536183308146, volume: 0.0634393063583815, height: 0.15822784810126578}
- {id: 2, label: BODY, length: 0.05601015123971432, volume: 0.0907514450867052, height: 0.3628691983122363}
- {id: 3, label: ARM_B, length: 0.20075519529498648, volume: 0.10476878612716764,
  height: 0.23263009845288327}
- {id: 4, label: BODY_LEGS, length: 0.3499230535977376, volume: 0.4664739884393064,
  height: 0.7461603375527425}
- {id: 5, label: LEG_A, length: 0.1566268973592464, volume: 0.15115606936416187, height: 0.28445850914205345}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
