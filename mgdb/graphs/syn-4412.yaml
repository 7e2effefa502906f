id: syn-4412
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1980
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1980
nodes:
- {id: 0, label: LEG_B, length: 0.22433688678615507, volume: 0.15814961131642666,
  height: 0.2207629768605378}
- {id: 1, label: BODY_LEGS, length: 0.13520164129995652, volume: 0.36370587485663314,
  height: 0.6346153846153846}
- {id: 2, label: ARM_B, length: 0.055061450025462325, volume: 0.06346374410602777,
  height: 0.8705128205128205}
- {id: 3, label: LEG_A, length: 0.22069875942576003, volume: 0.167707404103479, height: 0.22628205128205126}
- {id: 4, label: BODY, length: 0.018686512325323406, volume: 0.01159678858162355,
  height: 0.8141025641025641}
- {id: 5, label: HEAD, length: 0.07308877357076238, volume: 0.10233210144004078, height: 0.9166666666666664}
- {id: 6, label: ARM_A, length: 0.1464023841585832, volume: 0.10590034408054033, height: 0.7776134122287969}
- {id: 7, label: ARM_A, length: 0.10333024919634869, volume: 0.02408563782337199,
  height: 0.8733974358974359}
- {id: 8, label: UNLABELED, length: 0.023193343211648412, volume: 0.0030584936918567605,
  height: 0.9025641025641024}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [2, 7]
- [2, 8]
- [4, 5]
- [4, 6]
- [7, 8]
