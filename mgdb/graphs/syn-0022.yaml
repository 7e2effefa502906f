id: syn-0022
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.23163777863308238, volume: 0.09858314690529454,
  height: 0.8376919883769198}
- {id: 1, label: BODY_LEGS, length: 0.4299833662690943, volume: 0.7046979865771812,
  height: 0.36544410075121514}
- {id: 2, label: HEAD, length: 0.106741076464741, volume: 0.10067114093959731, height: 0.9031963470319636}
- {id: 3, label: ARM_A, length: 0.2316377786330824, volume: 0.09604772557792692, height: 0.8376919883769198}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
