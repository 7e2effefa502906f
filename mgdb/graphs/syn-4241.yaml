id: syn-4241
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_B, length: 0.1867726820822143, volume: 0.09636671441593958, height: 0.7333333333333332}
- {id: 1, label: HEAD, length: 0.061809879232024384, volume: 0.1169423101966402, height: 0.8934426229508196}
- {id: 2, label: BODY, length: 0.019359432536970853, volume: 0.015236358900898556,
  height: 0.7622950819672131}
- {id: 3, label: ARM_A, length: 0.18531910750183225, volume: 0.0838650865998177, height: 0.8594138102334825}
- {id: 4, label: LOWBODY, length: 0.08665615400642199, volume: 0.20106784737596042,
  height: 0.6147540983606558}
- {id: 5, label: LEG_B, length: 0.20931827422638744, volume: 0.23661935147805704,
  height: 0.28835645229087853}
- {id: 6, label: LEG_A, length: 0.2507644704141487, volume: 0.24990233103268655, height: 0.26069572171131555}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
