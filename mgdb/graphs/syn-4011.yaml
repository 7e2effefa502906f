id: syn-4011
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 600
nodes:
- {id: 0, label: LEG_A, length: 0.24747252081278306, volume: 0.23260490682397103,
  height: 0.2862658576944291}
- {id: 1, label: LEG_B, length: 0.2091581106415638, volume: 0.2116905751441212, height: 0.4075967859751644}
- {id: 2, label: BODY, length: 0.08883873374920188, volume: 0.22308620458506503, height: 0.6969111969111969}
- {id: 3, label: ARM_B, length: 0.1813692279419249, volume: 0.1183804799570988, height: 0.7626126126126126}
- {id: 4, label: HEAD, length: 0.09414983131806172, volume: 0.11703981766992895, height: 0.9045045045045047}
- {id: 5, label: ARM_A, length: 0.17901157553646466, volume: 0.09719801581981499,
  height: 0.7427606177606179}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
