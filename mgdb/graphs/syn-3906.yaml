id: syn-3906
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2070
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2070
nodes:
- {id: 0, label: LEG_B, length: 0.2491964046273795, volume: 0.24885041925885854, height: 0.25913802509547185}
- {id: 1, label: BODY, length: 0.07888532115473315, volume: 0.1925885853394644, height: 0.6482371794871794}
- {id: 2, label: LEG_A, length: 0.2481282190623587, volume: 0.25764133080876384, height: 0.2526709401709402}
- {id: 3, label: ARM_B, length: 0.1693789915548046, volume: 0.09467135515282661, height: 0.858974358974359}
- {id: 4, label: HEAD, length: 0.08949626773432326, volume: 0.11888017311333514, height: 0.8710407239819004}
- {id: 5, label: ARM_A, length: 0.1649147958664009, volume: 0.08736813632675142, height: 0.8618233618233617}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
