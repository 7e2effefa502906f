id: syn-3948
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3210
nodes:
- {id: 0, label: LEG_B, length: 0.22479779426991217, volume: 0.1733207445373617, height: 0.3031534860803152}
- {id: 1, label: LOWBODY, length: 0.10593732999813776, volume: 0.2944429457782573,
  height: 0.7418300653594773}
- {id: 2, label: LEG_A, length: 0.21956116039423296, volume: 0.17224170488265442,
  height: 0.3650793650793651}
- {id: 3, label: BODY, length: 0.02794025383362079, volume: 0.0410035068788778, height: 0.8878787878787879}
- {id: 4, label: ARM_A, length: 0.1886359556749609, volume: 0.1162665227947127, height: 0.8499999999999999}
- {id: 5, label: ARM_B, length: 0.1560192672742229, volume: 0.08322093336930132, height: 0.7987878787878789}
- {id: 6, label: HEAD, length: 0.07710823855491257, volume: 0.11950364175883463, height: 0.965034965034965}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
