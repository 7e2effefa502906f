id: syn-3914
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2190
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2190
nodes:
- {id: 0, label: LEG_A, length: 0.19827997586752727, volume: 0.13883062401678029,
  height: 0.18534080298786185}
- {id: 1, label: ARM_A, length: 0.15512955098021952, volume: 0.07773990561090718,
  height: 0.8073192239858907}
- {id: 2, label: BODY_LEGS, length: 0.18131599063441248, volume: 0.4326166754063975,
  height: 0.5652116402116403}
- {id: 3, label: BODY, length: 0.021852526542953426, volume: 0.0183534347142108, height: 0.755952380952381}
- {id: 4, label: HEAD, length: 0.07834095489946641, volume: 0.10461457787100158, height: 0.8494897959183672}
- {id: 5, label: LEG_B, length: 0.19409708143322105, volume: 0.1259832197168327, height: 0.17160017160017166}
- {id: 6, label: ARM_B, length: 0.17098391964219983, volume: 0.10186156266386996,
  height: 0.8571428571428571}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
