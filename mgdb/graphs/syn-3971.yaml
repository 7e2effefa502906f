id: syn-3971
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3900
nodes:
- {id: 0, label: BODY_LEGS, length: 0.311527930174115, volume: 0.22840390879478828,
  height: 0.11554621848739496}
- {id: 1, label: BODY_LEGS, length: 0.1982485758744363, volume: 0.47557003257328995,
  height: 0.4527210884353742}
- {id: 2, label: ARM_B, length: 0.21959306889568755, volume: 0.0977198697068404, height: 0.8111772486772486}
- {id: 3, label: HEAD, length: 0.08331613574477695, volume: 0.10723127035830621, height: 0.7611111111111111}
- {id: 4, label: ARM_A, length: 0.1873142893109841, volume: 0.09107491856677526, height: 0.7718894009216588}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
