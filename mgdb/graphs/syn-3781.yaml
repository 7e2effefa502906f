id: syn-3781
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 930
nodes:
- {id: 0, label: ARM_B, length: 0.12093820991076891, volume: 0.09033063006862134,
  height: 0.6835443037974686}
- {id: 1, label: LEG_B, length: 0.208539385841014, volume: 0.1272613849033063, height: 0.18717768401312698}
- {id: 2, label: UNLABELED, length: 0.015492975160396277, volume: 0.00611353711790393,
  height: 0.7848101265822784}
- {id: 3, label: HEAD, length: 0.0987102209130143, volume: 0.14946974422956957, height: 0.8987341772151898}
- {id: 4, label: BODY_LEGS, length: 0.1772356601840455, volume: 0.404865876481597,
  height: 0.5946457151171248}
- {id: 5, label: ARM_A, length: 0.17426003310929056, volume: 0.09494697442295696,
  height: 0.6652116979484941}
- {id: 6, label: LEG_A, length: 0.20482351488147058, volume: 0.12701185277604493,
  height: 0.1918022905364677}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
