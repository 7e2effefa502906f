id: syn-3946
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3270
nodes:
- {id: 0, label: LEG_B, length: 0.24522590106942443, volume: 0.23221330431233844,
  height: 0.2785486689279472}
- {id: 1, label: LEG_A, length: 0.23655395870129728, volume: 0.2535709427288804, height: 0.3662598525298753}
- {id: 2, label: BODY, length: 0.09943834083537627, volume: 0.21915385661814718, height: 0.7321859903381642}
- {id: 3, label: ARM_A, length: 0.19519639606515837, volume: 0.09155216977282002,
  height: 0.7826086956521737}
- {id: 4, label: ARM_B, length: 0.15357773741532116, volume: 0.09087199020541423,
  height: 0.7469806763285024}
- {id: 5, label: HEAD, length: 0.07000766591342232, volume: 0.11263773636239967, height: 0.9432367149758455}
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
