id: syn-0490
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 2
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22818659203785913, volume: 0.22875236084879463,
  height: 0.2643467643467642}
- {id: 1, label: LOWBODY, length: 0.09074117590466432, volume: 0.2231974225086102,
  height: 0.6282051282051282}
- {id: 2, label: LEG_A, length: 0.2405251238664172, volume: 0.23330741028774582, height: 0.2628205128205127}
- {id: 3, label: ARM_B, length: 0.16014315489645006, volume: 0.07232529718920121,
  height: 0.9210193099081988}
- {id: 4, label: BODY, length: 0.020442999257151193, volume: 0.03632929674480614,
  height: 0.7521367521367521}
- {id: 5, label: HEAD, length: 0.07260197076853672, volume: 0.11432063104099546, height: 0.8586456278763971}
- {id: 6, label: ARM_A, length: 0.16081341612882172, volume: 0.0907676924786135, height: 0.7808105872622001}
- {id: 7, label: UNLABELED, length: 0.0265455671400997, volume: 0.0009998889012331966,
  height: 0.9205128205128205}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [6, 7]
