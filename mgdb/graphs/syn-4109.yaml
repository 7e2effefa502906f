id: syn-4109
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
- {id: 0, label: ARM_B, length: 0.17829728420146296, volume: 0.08028303170499389,
  height: 0.693607305936073}
- {id: 1, label: BODY, length: 0.01873968938452727, volume: 0.021227377874540754,
  height: 0.773972602739726}
- {id: 2, label: HEAD, length: 0.0754026871113081, volume: 0.11375697373792353, height: 0.8972602739726028}
- {id: 3, label: LOWBODY, length: 0.08530840220174941, volume: 0.2130902163559668,
  height: 0.6438356164383562}
- {id: 4, label: LEG_B, length: 0.2407478986617671, volume: 0.24397877262212544, height: 0.2681017612524462}
- {id: 5, label: ARM_A, length: 0.15782156955952867, volume: 0.10504830589195809,
  height: 0.7650158061116964}
- {id: 6, label: LEG_A, length: 0.24368246887965642, volume: 0.2226153218124915, height: 0.25440313111545987}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
