id: syn-3876
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1140
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1140
nodes:
- {id: 0, label: LEG_B, length: 0.23194774328384715, volume: 0.2800367261280168, height: 0.3698568872987478}
- {id: 1, label: LEG_A, length: 0.2426885106408022, volume: 0.22324239244491081, height: 0.32604895104895093}
- {id: 2, label: BODY, length: 0.06919693156450034, volume: 0.18074501573976917, height: 0.8233173076923077}
- {id: 3, label: ARM_B, length: 0.17605024971442074, volume: 0.08919202518363065,
  height: 0.7650862068965515}
- {id: 4, label: ARM_A, length: 0.1959554947309164, volume: 0.09693074501573976, height: 0.7576622596153845}
- {id: 5, label: HEAD, length: 0.08416107006551334, volume: 0.12985309548793283, height: 0.9586538461538462}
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
