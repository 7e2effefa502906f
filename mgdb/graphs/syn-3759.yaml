id: syn-3759
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 270
nodes:
- {id: 0, label: LEG_B, length: 0.24216139231661965, volume: 0.1340192926045016, height: 0.21054387721054388}
- {id: 1, label: BODY_LEGS, length: 0.22322653302014295, volume: 0.48038585209003204,
  height: 0.6112482853223594}
- {id: 2, label: HEAD_UPARM, length: 0.10671678747962757, volume: 0.16038585209003214,
  height: 0.9007504236262407}
- {id: 3, label: LEG_A, length: 0.25462282916618684, volume: 0.135048231511254, height: 0.20500324886289797}
- {id: 4, label: ARM_A, length: 0.17327245801742297, volume: 0.09016077170418005,
  height: 0.7239368998628258}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
