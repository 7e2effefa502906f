id: syn-4681
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_B, length: 0.1465054092196443, volume: 0.1133635831381733, height: 0.7781561026715559}
- {id: 1, label: BODY_LEGS, length: 0.21838444431119003, volume: 0.4499414519906323,
  height: 0.5483512999365883}
- {id: 2, label: LEG_B, length: 0.19260207773196272, volume: 0.08408957845433256,
  height: 0.13873676524278936}
- {id: 3, label: HEAD_UPARM, length: 0.10607615637546683, volume: 0.18713407494145198,
  height: 0.8912492073557386}
- {id: 4, label: ARM_A, length: 0.14627886080349034, volume: 0.07633196721311475,
  height: 0.6634036144578314}
- {id: 5, label: LEG_A, length: 0.1901530515582458, volume: 0.08913934426229507, height: 0.13873676524278936}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
