id: syn-2131
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.20467377359457592, volume: 0.13674895895300418,
  height: 0.7079326923076925}
- {id: 1, label: LEG_B, length: 0.230831845741503, volume: 0.2354997025580012, height: 0.23689458689458687}
- {id: 2, label: BODY, length: 0.07906585353785889, volume: 0.1310232004759072, height: 0.5767399267399267}
- {id: 3, label: HEAD_UPARM, length: 0.112847398898403, volume: 0.17311124330755503,
  height: 0.8457875457875458}
- {id: 4, label: ARM_A, length: 0.15979247156368084, volume: 0.09027364663890541,
  height: 0.5997041420118343}
- {id: 5, label: LEG_A, length: 0.2127886566639785, volume: 0.233343248066627, height: 0.22956259426847664}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
