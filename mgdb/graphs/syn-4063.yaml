id: syn-4063
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2340
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2340
nodes:
- {id: 0, label: LEG_B, length: 0.23314079906433371, volume: 0.2364315242032271, height: 0.24490740740740743}
- {id: 1, label: ARM_B, length: 0.1430654623538074, volume: 0.09014535271369516, height: 0.7887731481481481}
- {id: 2, label: BODY, length: 0.09152245157816719, volume: 0.20816108814508605, height: 0.6391612200435729}
- {id: 3, label: HEAD, length: 0.07270500058026451, volume: 0.11134817975730098, height: 0.867063492063492}
- {id: 4, label: LEG_A, length: 0.24112385405863915, volume: 0.2572342979063876, height: 0.2325837742504409}
- {id: 5, label: ARM_A, length: 0.1812505717440996, volume: 0.09561274836644887, height: 0.8217592592592593}
- {id: 6, label: UNLABELED, length: 0.03719186062068864, volume: 0.0010668089078543807,
  height: 0.9761904761904764}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [5, 6]
