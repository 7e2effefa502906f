id: syn-4245
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.18917377432589233, volume: 0.0973360655737705, height: 0.750907441016334}
- {id: 1, label: BODY_LEGS, length: 0.1354901658140333, volume: 0.37615266393442626,
  height: 0.6054385964912281}
- {id: 2, label: HEAD, length: 0.09436227051344132, volume: 0.11987704918032788, height: 0.8939628482972135}
- {id: 3, label: LEG_B, length: 0.2055362449585755, volume: 0.15535348360655737, height: 0.19436749769159747}
- {id: 4, label: ARM_A, length: 0.17435154159568703, volume: 0.10015368852459017,
  height: 0.8251879699248121}
- {id: 5, label: LEG_A, length: 0.20108600279237052, volume: 0.15112704918032788,
  height: 0.2211042311661507}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
