id: syn-2149
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1635181879111953, volume: 0.08840233149006128, height: 0.5891335227272726}
- {id: 1, label: HEAD, length: 0.07108620952002669, volume: 0.11478104917052757, height: 0.7840909090909091}
- {id: 2, label: BODY, length: 0.08370482539714148, volume: 0.20086683604842326, height: 0.5909090909090909}
- {id: 3, label: UNLABELED, length: 0.012243571016010629, volume: 0.002989089822149156,
  height: 0.6931818181818181}
- {id: 4, label: ARM_A, length: 0.16377884243834137, volume: 0.10588850694963385,
  height: 0.8381661442006271}
- {id: 5, label: LEG_B, length: 0.23963422504780454, volume: 0.24009863996413094,
  height: 0.24999999999999997}
- {id: 6, label: LEG_A, length: 0.2280583235075888, volume: 0.24540427439844567, height: 0.2574896694214877}
- {id: 7, label: UNLABELED, length: 0.01791193473329512, volume: 0.0011956359288596624,
  height: 0.9857954545454545}
- {id: 8, label: UNLABELED, length: 0.020063880428596075, volume: 0.0003736362277686445,
  height: 0.9943181818181818}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 7]
- [4, 8]
- [5, 6]
- [7, 8]
