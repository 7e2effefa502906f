id: syn-4050
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1950
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1950
nodes:
- {id: 0, label: ARM_B, length: 0.1673860791830981, volume: 0.1063214614272572, height: 0.837861372344131}
- {id: 1, label: LEG_B, length: 0.24195165863582085, volume: 0.2529898804047838, height: 0.3316498316498316}
- {id: 2, label: HEAD, length: 0.08385962462773106, volume: 0.1265606518596399, height: 0.8434343434343432}
- {id: 3, label: LOWBODY, length: 0.018553158806795852, volume: 0.01235379156262321,
  height: 0.7558922558922557}
- {id: 4, label: LOWBODY, length: 0.0663514588640029, volume: 0.16809041924037324,
  height: 0.6524334251606978}
- {id: 5, label: LEG_A, length: 0.2621032228047168, volume: 0.24142462872913656, height: 0.30479210711768845}
- {id: 6, label: BODY, length: 0.017971984832364025, volume: 0.020896307004862662,
  height: 0.773989898989899}
- {id: 7, label: LOWBODY, length: 0.038498755402307204, volume: 0.02168484689183861,
  height: 0.7582972582972581}
- {id: 8, label: ARM_A, length: 0.1033240568431632, volume: 0.049678012879484826,
  height: 0.8470819304152637}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [6, 7]
- [6, 8]
- [7, 8]
