id: syn-4242
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_A, length: 0.20027245170642305, volume: 0.10097407051721773,
  height: 0.8246305418719212}
- {id: 1, label: LOWBODY, length: 0.07298140173168742, volume: 0.16696391823295376,
  height: 0.6264367816091955}
- {id: 2, label: BODY, length: 0.018973813687479735, volume: 0.011387021539305804,
  height: 0.7183908045977011}
- {id: 3, label: HEAD, length: 0.06914072137097776, volume: 0.1114007408423652, height: 0.8045977011494251}
- {id: 4, label: ARM_B, length: 0.16399533965550597, volume: 0.08794073261078336,
  height: 0.7743295019157088}
- {id: 5, label: LEG_A, length: 0.26442227385123074, volume: 0.30319659761284123,
  height: 0.2599469496021219}
- {id: 6, label: LEG_B, length: 0.2102139979966952, volume: 0.21813691864453286, height: 0.7193486590038313}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
