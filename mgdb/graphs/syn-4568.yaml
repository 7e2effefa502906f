id: syn-4568
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 375
nodes:
- {id: 0, label: ARM_B, length: 0.12212765283422398, volume: 0.09757955314827353,
  height: 0.7500000000000002}
- {id: 1, label: LEG_B, length: 0.25150743385424756, volume: 0.21352403520649968,
  height: 0.2572916666666667}
- {id: 2, label: LOWBODY, length: 0.10602584544192847, volume: 0.20023696682464456,
  height: 0.6458333333333334}
- {id: 3, label: BODY, length: 0.025926222130691203, volume: 0.01997291807718348,
  height: 0.7777777777777777}
- {id: 4, label: LEG_A, length: 0.2303677542760379, volume: 0.21919431279620852, height: 0.27119883040935666}
- {id: 5, label: HEAD_UPARM, length: 0.09866701633685075, volume: 0.15986797562626948,
  height: 0.8958333333333334}
- {id: 6, label: ARM_A, length: 0.16537807512602015, volume: 0.0896242383209208, height: 0.6394927536231886}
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
