id: syn-3818
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2040
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2040
nodes:
- {id: 0, label: ARM_B, length: 0.13500592168801456, volume: 0.11696977626586419,
  height: 0.6979286536248563}
- {id: 1, label: HEAD, length: 0.09741442372906141, volume: 0.14470757555933533, height: 0.8979895755770663}
- {id: 2, label: LEG_B, length: 0.20339514303366413, volume: 0.13960486719874396,
  height: 0.21052631578947362}
- {id: 3, label: ARM_A, length: 0.16417624937642658, volume: 0.09014784770378124,
  height: 0.6951018161805175}
- {id: 4, label: LEG_A, length: 0.23228564541345548, volume: 0.14483841423524793,
  height: 0.20063291139240505}
- {id: 5, label: BODY_LEGS, length: 0.16772261675937788, volume: 0.36373151903702733,
  height: 0.608063759962494}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
