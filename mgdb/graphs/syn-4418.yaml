id: syn-4418
topology: ARM+BODY+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2430
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2430
nodes:
- {id: 0, label: LOWARM_A, length: 0.09991261039684055, volume: 0.08199195171026158,
  height: 0.5866666666666668}
- {id: 1, label: LEG_A, length: 0.2636015952451927, volume: 0.2013329979879276, height: 0.2615151515151514}
- {id: 2, label: BODY, length: 0.015147643022757902, volume: 0.012952716297786722,
  height: 0.5599999999999999}
- {id: 3, label: BODY_UPARM, length: 0.10012114551112083, volume: 0.22547786720321933,
  height: 0.6805228758169936}
- {id: 4, label: LEG_B, length: 0.262775560188647, volume: 0.2279929577464789, height: 0.2675968992248062}
- {id: 5, label: HEAD_UPARM, length: 0.09901976543572652, volume: 0.14876760563380284,
  height: 0.8997222222222222}
- {id: 6, label: ARM_A, length: 0.15942168019971456, volume: 0.10148390342052314,
  height: 0.7109259259259259}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
