id: syn-4622
topology: ARM*2+BODY_LEGS+HEAD/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2085
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2085
nodes:
- {id: 0, label: BODY_LEGS, length: 0.19497031901417516, volume: 0.4853051996985683,
  height: 0.5226495726495726}
- {id: 1, label: ARM_B, length: 0.06266259310720519, volume: 0.07332328560663151,
  height: 0.7964646464646464}
- {id: 2, label: HEAD, length: 0.08108397404399147, volume: 0.10316503391107763, height: 0.8445601851851852}
- {id: 3, label: ARM_A, length: 0.1687759780222792, volume: 0.10557648831951773, height: 0.853942652329749}
- {id: 4, label: BODY_LEGS, length: 0.3204394392980676, volume: 0.18952524491333836,
  height: 0.1323671497584541}
- {id: 5, label: UNLABELED, length: 0.025385169053218366, volume: 0.005727204220045216,
  height: 0.8659259259259259}
- {id: 6, label: UNLABELED, length: 0.029859194773719636, volume: 0.0075357950263752835,
  height: 0.857037037037037}
- {id: 7, label: UNLABELED, length: 0.013698441984992196, volume: 0.0034664657121326304,
  height: 0.837037037037037}
- {id: 8, label: ARM_A, length: 0.10312489070235119, volume: 0.026375282592313493,
  height: 0.9105555555555557}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 7]
- [2, 3]
- [2, 5]
- [2, 6]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
- [7, 8]
