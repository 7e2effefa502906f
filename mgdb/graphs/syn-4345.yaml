id: syn-4345
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 1110
nodes:
- {id: 0, label: LEG_A, length: 0.242377840984368, volume: 0.16512671594508976, height: 0.2402066810862773}
- {id: 1, label: ARM_A, length: 0.17614842562675953, volume: 0.09767687434002113,
  height: 0.7855455833726972}
- {id: 2, label: LOWBODY, length: 0.1273850940898198, volume: 0.2852428722280887,
  height: 0.6434007392911503}
- {id: 3, label: BODY, length: 0.02453421891501417, volume: 0.029699049630411832,
  height: 0.8082191780821918}
- {id: 4, label: HEAD_UPARM, length: 0.07603683481678068, volume: 0.14374340021119325,
  height: 0.9178082191780823}
- {id: 5, label: LEG_B, length: 0.2427144652107463, volume: 0.17674234424498417, height: 0.2339904220960018}
- {id: 6, label: ARM_B, length: 0.11080312035651141, volume: 0.1017687434002112, height: 0.6894977168949772}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
