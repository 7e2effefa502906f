id: syn-2141
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1900908255637664, volume: 0.09529106414534669, height: 0.8855218855218856}
- {id: 1, label: LEG_B, length: 0.22129368602583718, volume: 0.2755654430849092, height: 0.28560606060606053}
- {id: 2, label: LOWBODY, length: 0.059663867714275426, volume: 0.139265850945495,
  height: 0.6072261072261071}
- {id: 3, label: HEAD, length: 0.08562756600088237, volume: 0.11479421579532817, height: 0.8399621212121211}
- {id: 4, label: BODY, length: 0.06361652755788792, volume: 0.035001853911753804,
  height: 0.7307692307692306}
- {id: 5, label: LEG_A, length: 0.2036606742029614, volume: 0.2512421208750464, height: 0.24507575757575756}
- {id: 6, label: ARM_A, length: 0.17604685293438935, volume: 0.08883945124212089,
  height: 0.856749311294766}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 6]
