id: syn-4676
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 825
nodes:
- {id: 0, label: ARM_B, length: 0.15235673099011873, volume: 0.11427954201771441,
  height: 0.6983529411764706}
- {id: 1, label: LEG_B, length: 0.2220835005460578, volume: 0.15136458558363936, height: 0.2244858919177427}
- {id: 2, label: BODY_LEGS, length: 0.15435070695916545, volume: 0.31036220926045943,
  height: 0.6177978883861238}
- {id: 3, label: HEAD_UPARM, length: 0.10015120377840832, volume: 0.18096061064304747,
  height: 0.8934984520123838}
- {id: 4, label: LEG_A, length: 0.22574931524358338, volume: 0.14891625261035502,
  height: 0.2530443756449948}
- {id: 5, label: ARM_A, length: 0.1453085424826663, volume: 0.09411679988478433, height: 0.6240000000000001}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
