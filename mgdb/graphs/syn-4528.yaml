id: syn-4528
topology: BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 195
nodes:
- {id: 0, label: LOWARM_A, length: 0.12823779363296556, volume: 0.09071674160275059,
  height: 0.5674603174603174}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2606224387684028, volume: 0.48417526227629376,
  height: 0.8055555555555554}
- {id: 2, label: LEG_B, length: 0.22114997658350258, volume: 0.09547738693467336,
  height: 0.15407407407407409}
- {id: 3, label: BODY_LEGS, length: 0.17752694792154217, volume: 0.24861147844485584,
  height: 0.4717813051146385}
- {id: 4, label: LEG_A, length: 0.212462843093587, volume: 0.08101913074142643, height: 0.19731040564373897}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
