id: syn-3868
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 900
nodes:
- {id: 0, label: LEG_B, length: 0.2361566410534819, volume: 0.2378622506586376, height: 0.34323858742463387}
- {id: 1, label: LEG_A, length: 0.24351935009356285, volume: 0.2255676828503325, height: 0.3434744268077601}
- {id: 2, label: BODY, length: 0.07918832031699838, volume: 0.19558399197089452, height: 0.787037037037037}
- {id: 3, label: ARM_B, length: 0.14188046718875422, volume: 0.09848199723999498,
  height: 0.7466666666666666}
- {id: 4, label: HEAD, length: 0.091060624750045, volume: 0.141638439342617, height: 0.9525462962962963}
- {id: 5, label: ARM_A, length: 0.17942470287897974, volume: 0.09986199974909046,
  height: 0.7367724867724867}
- {id: 6, label: UNLABELED, length: 0.02876989371817787, volume: 0.00100363818843307,
  height: 0.4999999999999999}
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
- [5, 6]
