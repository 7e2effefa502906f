id: syn-2636
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1686169965287152, volume: 0.10391120507399577, height: 0.8060477202929364}
- {id: 1, label: LEG_B, length: 0.24216473404328734, volume: 0.25317124735729385,
  height: 0.3123326639892905}
- {id: 2, label: LOWBODY, length: 0.06773341264299573, volume: 0.1940803382663848,
  height: 0.6927710843373494}
- {id: 3, label: HEAD, length: 0.07316466253282017, volume: 0.106553911205074, height: 0.9156626506024096}
- {id: 4, label: BODY, length: 0.02057514569130183, volume: 0.02029598308668076, height: 0.8122489959839356}
- {id: 5, label: LEG_A, length: 0.24111818987395706, volume: 0.24429175475687107,
  height: 0.2952610441767068}
- {id: 6, label: ARM_A, length: 0.1463293250656403, volume: 0.0748414376321353, height: 0.7785625259659328}
- {id: 7, label: UNLABELED, length: 0.016155240230622425, volume: 0.0008456659619450318,
  height: 0.6204819277108434}
- {id: 8, label: UNLABELED, length: 0.02414229339065993, volume: 0.0020084566596194507,
  height: 0.6144578313253013}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
