id: syn-3866
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 750
nodes:
- {id: 0, label: BODY_LEGS, length: 0.4058790402539872, volume: 0.6880129321064411,
  height: 0.4890909090909092}
- {id: 1, label: ARM_A, length: 0.23482722389795888, volume: 0.10047251927381247,
  height: 0.7507210031347962}
- {id: 2, label: ARM_B, length: 0.24635072465108823, volume: 0.09848296443670727,
  height: 0.7581818181818182}
- {id: 3, label: HEAD, length: 0.11294301119696568, volume: 0.11303158418303903, height: 0.9423030303030304}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
