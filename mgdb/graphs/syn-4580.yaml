id: syn-4580
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2535
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2535
nodes:
- {id: 0, label: ARM_A, length: 0.12689327641459106, volume: 0.08872523233385936,
  height: 0.6311728395061728}
- {id: 1, label: UNLABELED, length: 0.014771750318123555, volume: 0.008504295984569523,
  height: 0.7361111111111112}
- {id: 2, label: HEAD_UPARM, length: 0.11530832665951296, volume: 0.16570226196738558,
  height: 0.875}
- {id: 3, label: BODY, length: 0.07099307570514234, volume: 0.1459758022093635, height: 0.638888888888889}
- {id: 4, label: ARM_B, length: 0.18355112775994134, volume: 0.12651236191478168,
  height: 0.8912037037037038}
- {id: 5, label: LEG_A, length: 0.25363922745129125, volume: 0.23101876205505872,
  height: 0.271494708994709}
- {id: 6, label: LEG_B, length: 0.2348432156913974, volume: 0.23356128353498157, height: 0.2850694444444444}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
