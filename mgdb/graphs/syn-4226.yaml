id: syn-4226
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 750
nodes:
- {id: 0, label: ARM_B, length: 0.15653793391290008, volume: 0.09339991901741125,
  height: 0.7365890688259108}
- {id: 1, label: HEAD, length: 0.08126695778502001, volume: 0.11607504386556891, height: 0.9065789473684208}
- {id: 2, label: LEG_B, length: 0.2418714744301963, volume: 0.23565933324335267, height: 0.28863381858902576}
- {id: 3, label: BODY, length: 0.1086484742066894, volume: 0.257254690241598, height: 0.6589335180055399}
- {id: 4, label: LEG_A, length: 0.2155426206599265, volume: 0.1977324875151842, height: 0.3133001422475106}
- {id: 5, label: ARM_A, length: 0.19613253900526773, volume: 0.09987852611688486,
  height: 0.7642543859649124}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
