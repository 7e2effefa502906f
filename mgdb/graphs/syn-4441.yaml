id: syn-4441
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.09924837232356316, volume: 0.07653686015184913,
  height: 0.6474609375}
- {id: 1, label: LEG_A, length: 0.28314275512665804, volume: 0.22483468038207202,
  height: 0.2855324074074073}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.1468359168355744, volume: 0.31753612539799164,
  height: 0.8515625}
- {id: 3, label: BODY, length: 0.02525527009324697, volume: 0.01959343619887338, height: 0.68359375}
- {id: 4, label: LOWBODY, length: 0.021290747956863598, volume: 0.016776879745285328,
  height: 0.6527777777777777}
- {id: 5, label: ARM_A, length: 0.04810786401357043, volume: 0.0896399706098457, height: 0.701171875}
- {id: 6, label: LOWBODY, length: 0.016288360541761478, volume: 0.01873622336517267,
  height: 0.6215277777777777}
- {id: 7, label: LEG_A, length: 0.2682930879392527, volume: 0.16458486407053635, height: 0.2787642045454545}
- {id: 8, label: LEG_B, length: 0.09153762516950921, volume: 0.07176096007837375,
  height: 0.6004464285714285}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
