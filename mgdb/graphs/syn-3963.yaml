id: syn-3963
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3660
nodes:
- {id: 0, label: BODY_LEGS, length: 0.3795953600625218, volume: 0.24800104863022676,
  height: 0.14846743295019163}
- {id: 1, label: BODY_LEGS, length: 0.16206704685554602, volume: 0.4233844540568882,
  height: 0.5172413793103448}
- {id: 2, label: ARM_B, length: 0.1663012501076773, volume: 0.09345916896054529, height: 0.8378489326765188}
- {id: 3, label: BODY, length: 0.023381929627514456, volume: 0.020579368200288373,
  height: 0.7126436781609196}
- {id: 4, label: HEAD, length: 0.07537094852203438, volume: 0.11154804037226373, height: 0.8160919540229885}
- {id: 5, label: ARM_A, length: 0.19328346482470607, volume: 0.10302791977978765,
  height: 0.8355973528387322}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
