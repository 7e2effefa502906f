id: syn-2582
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17269669794754108, volume: 0.08978393119362282,
  height: 0.7069830246913581}
- {id: 1, label: HEAD, length: 0.08381189261591948, volume: 0.10719530102790015, height: 0.900871459694989}
- {id: 2, label: BODY, length: 0.0859389982080216, volume: 0.20746800923012376, height: 0.6793372319688109}
- {id: 3, label: LEG_B, length: 0.2402189956090948, volume: 0.26494650723725616, height: 0.2960336222747571}
- {id: 4, label: ARM_A, length: 0.17956442301393039, volume: 0.09418921753723516,
  height: 0.703890759446315}
- {id: 5, label: LEG_A, length: 0.23776899260549267, volume: 0.23641703377386197,
  height: 0.283179012345679}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
