id: syn-4424
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2610
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2610
nodes:
- {id: 0, label: ARM_A, length: 0.12719503488284753, volume: 0.08934524603280437,
  height: 0.6760644418872265}
- {id: 1, label: HEAD, length: 0.09010371272653374, volume: 0.12735031337511668, height: 0.8600148920327624}
- {id: 2, label: BODY, length: 0.0818482633753792, volume: 0.19362581677557006, height: 0.6400316455696202}
- {id: 3, label: ARM_B, length: 0.19145321518154235, volume: 0.0989465262034938, height: 0.8640261331155575}
- {id: 4, label: LEG_A, length: 0.25012447394477366, volume: 0.24109881317509002,
  height: 0.2555884729329382}
- {id: 5, label: LEG_B, length: 0.2592752998889235, volume: 0.24963328443792507, height: 0.2616951018161804}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
