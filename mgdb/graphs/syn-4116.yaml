id: syn-4116
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 810
nodes:
- {id: 0, label: ARM_B, length: 0.16633348114218546, volume: 0.09322257383966245,
  height: 0.7518552875695732}
- {id: 1, label: LEG_B, length: 0.20707173709599438, volume: 0.16824894514767932,
  height: 0.2422077922077922}
- {id: 2, label: BODY, length: 0.13962271463995027, volume: 0.3516613924050633, height: 0.6318681318681317}
- {id: 3, label: UNLABELED, length: 0.012437214496786357, volume: 0.004746835443037975,
  height: 0.8051948051948051}
- {id: 4, label: HEAD, length: 0.07431078622287468, volume: 0.10456223628691982, height: 0.9090909090909092}
- {id: 5, label: LEG_A, length: 0.22563122140691774, volume: 0.17260021097046413,
  height: 0.23409923409923405}
- {id: 6, label: ARM_A, length: 0.17459284499529096, volume: 0.104957805907173, height: 0.7820037105751392}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
