id: syn-4245
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 450
nodes:
- {id: 0, label: LEG_A, length: 0.24323856392701124, volume: 0.24373333333333333,
  height: 0.23977174849267865}
- {id: 1, label: LEG_B, length: 0.2420301012592157, volume: 0.23733333333333337, height: 0.2593694885361552}
- {id: 2, label: LOWBODY, length: 0.08991897382752355, volume: 0.2156, height: 0.6522331154684095}
- {id: 3, label: BODY, length: 0.01913449649441285, volume: 0.01666666666666667, height: 0.7847222222222222}
- {id: 4, label: HEAD, length: 0.08568754979792727, volume: 0.10880000000000001, height: 0.9027777777777778}
- {id: 5, label: ARM_A, length: 0.18722334787811382, volume: 0.09920000000000001,
  height: 0.7347222222222223}
- {id: 6, label: ARM_B, length: 0.13276696681579575, volume: 0.07866666666666668,
  height: 0.7771464646464645}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
