id: syn-2120
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.18915058272847632, volume: 0.11880510793554272,
  height: 0.7888291517323777}
- {id: 1, label: LEG_B, length: 0.2526483381929267, volume: 0.24353906962602617, height: 0.2853260869565217}
- {id: 2, label: BODY, length: 0.08272160026514065, volume: 0.17892976588628762, height: 0.6742724867724869}
- {id: 3, label: LEG_A, length: 0.24313457503627078, volume: 0.21670720583764067,
  height: 0.2856691919191918}
- {id: 4, label: HEAD, length: 0.058309567721373426, volume: 0.1116600790513834, height: 0.9370370370370372}
- {id: 5, label: ARM_A, length: 0.03595782820652297, volume: 0.06232897537245363,
  height: 0.8201058201058201}
- {id: 6, label: ARM_B, length: 0.13807750784928915, volume: 0.06802979629066587,
  height: 0.860925925925926}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [4, 5]
- [4, 6]
- [5, 6]
