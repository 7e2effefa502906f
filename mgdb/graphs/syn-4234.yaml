id: syn-4234
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_A, length: 0.17533078244817416, volume: 0.11106506423539163,
  height: 0.8123287671232876}
- {id: 1, label: HEAD, length: 0.07771190809644889, volume: 0.11548556430446194, height: 0.9178082191780823}
- {id: 2, label: LOWBODY, length: 0.08783318268407132, volume: 0.19574526868351982,
  height: 0.678082191780822}
- {id: 3, label: BODY, length: 0.02296645575769986, volume: 0.029285812957590824,
  height: 0.8082191780821918}
- {id: 4, label: ARM_B, length: 0.15738529026348322, volume: 0.07556292305567067,
  height: 0.8970065956367327}
- {id: 5, label: LEG_A, length: 0.25248772321353996, volume: 0.24174609752728277,
  height: 0.2631885747595452}
- {id: 6, label: LEG_B, length: 0.22628465753658272, volume: 0.23110926923608233,
  height: 0.5145767474534597}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
