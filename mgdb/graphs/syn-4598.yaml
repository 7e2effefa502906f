id: syn-4598
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 465
nodes:
- {id: 0, label: LOWARM_A, length: 0.09203674338744247, volume: 0.08049444485321167,
  height: 0.6224806201550388}
- {id: 1, label: BODY_ARM, length: 0.08509563274240965, volume: 0.16731660657788242,
  height: 0.7093023255813954}
- {id: 2, label: LEG_B, length: 0.22581135490109977, volume: 0.13273489809432712,
  height: 0.20523255813953492}
- {id: 3, label: BODY_LEGS, length: 0.10173887152539486, volume: 0.19976455006989915,
  height: 0.5290697674418605}
- {id: 4, label: LEG_A, length: 0.23170254879921107, volume: 0.13038039879331909,
  height: 0.2043604651162791}
- {id: 5, label: HEAD_UPARM, length: 0.12036195955125727, volume: 0.20528290780663672,
  height: 0.8953488372093024}
- {id: 6, label: ARM_A, length: 0.14325288909318498, volume: 0.0840261938047237, height: 0.704246713852376}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
