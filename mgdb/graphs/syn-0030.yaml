id: syn-0030
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1846556398544723, volume: 0.09669992325402917, height: 0.8040540540540538}
- {id: 1, label: BODY, length: 0.08590736122847588, volume: 0.2234842670759785, height: 0.6764705882352942}
- {id: 2, label: LEG_B, length: 0.24355646254644706, volume: 0.2425172678434382, height: 0.2776412776412776}
- {id: 3, label: HEAD, length: 0.0899211139188256, volume: 0.10330007674597082, height: 0.9045045045045047}
- {id: 4, label: LEG_A, length: 0.24742595240869292, volume: 0.24635456638526476,
  height: 0.2726726726726726}
- {id: 5, label: ARM_A, length: 0.14853347004308642, volume: 0.0876438986953185, height: 0.7134009009009009}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
