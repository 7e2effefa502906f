id: syn-3914
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2310
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2310
nodes:
- {id: 0, label: ARM_A, length: 0.11322286778240784, volume: 0.07209908735332464,
  height: 0.6180555555555556}
- {id: 1, label: LOWBODY, length: 0.0744997817433948, volume: 0.14589308996088657,
  height: 0.6666666666666666}
- {id: 2, label: BODY, length: 0.024613055678102378, volume: 0.031942633637548894,
  height: 0.7708333333333333}
- {id: 3, label: HEAD_UPARM, length: 0.09865632354973897, volume: 0.16910039113428943,
  height: 0.8958333333333334}
- {id: 4, label: ARM_B, length: 0.14487138165877841, volume: 0.11486310299869622,
  height: 0.6944444444444444}
- {id: 5, label: LEG_A, length: 0.2725248086655471, volume: 0.22816166883963493, height: 0.2787037037037036}
- {id: 6, label: LEG_B, length: 0.2716117809220306, volume: 0.2379400260756193, height: 0.28179012345679016}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
