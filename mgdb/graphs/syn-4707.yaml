id: syn-4707
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2265
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2265
nodes:
- {id: 0, label: LEG_A, length: 0.21491480256946768, volume: 0.1557394592280802, height: 0.22349397590361444}
- {id: 1, label: BODY_LEGS, length: 0.1444374191857054, volume: 0.33573517871156455,
  height: 0.6204819277108434}
- {id: 2, label: LEG_B, length: 0.21670937396010273, volume: 0.15238638795748022,
  height: 0.22409638554216865}
- {id: 3, label: ARM_A, length: 0.1820495452407598, volume: 0.12534779196689735, height: 0.8938253012048194}
- {id: 4, label: BODY, length: 0.01703021532996458, volume: 0.015338517514446745,
  height: 0.7965194109772423}
- {id: 5, label: HEAD_UPARM, length: 0.08237451402393225, volume: 0.13983020617821218,
  height: 0.903078982597055}
- {id: 6, label: ARM_B, length: 0.14248412969006755, volume: 0.07562245844331883,
  height: 0.8284805890227578}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
