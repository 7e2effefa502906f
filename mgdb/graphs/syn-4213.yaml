id: syn-4213
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 360
nodes:
- {id: 0, label: UNLABELED, length: 0.03760393852752518, volume: 0.002116402116402116,
  height: 0.7800925925925926}
- {id: 1, label: ARM_A, length: 0.16850393552478812, volume: 0.09034391534391534,
  height: 0.7866161616161615}
- {id: 2, label: ARM_B, length: 0.17429561792122777, volume: 0.10714285714285714,
  height: 0.7811447811447811}
- {id: 3, label: HEAD, length: 0.09669335634141413, volume: 0.12486772486772486, height: 0.8811728395061728}
- {id: 4, label: BODY, length: 0.07158820987218593, volume: 0.1791005291005291, height: 0.639814814814815}
- {id: 5, label: LEG_A, length: 0.22602349875172578, volume: 0.25304232804232807,
  height: 0.2579365079365079}
- {id: 6, label: LEG_B, length: 0.2252914430611331, volume: 0.24338624338624337, height: 0.251937984496124}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
