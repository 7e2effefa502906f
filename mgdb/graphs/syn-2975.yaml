id: syn-2975
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14365746330016302, volume: 0.09308251517649706,
  height: 0.8839285714285713}
- {id: 1, label: HEAD, length: 0.14848682302356825, volume: 0.1578355692123211, height: 0.9411421911421911}
- {id: 2, label: LEG_B, length: 0.2066837343217047, volume: 0.23787753878438136, height: 0.44271685761047463}
- {id: 3, label: BODY, length: 0.07466963814129841, volume: 0.16518024432286593, height: 0.7183257918552037}
- {id: 4, label: ARM_A, length: 0.17621763041120064, volume: 0.0988533313347823, height: 0.883434547908232}
- {id: 5, label: LEG_A, length: 0.227602138349396, volume: 0.24687101851157914, height: 0.30205128205128207}
- {id: 6, label: UNLABELED, length: 0.011341286226334416, volume: 0.0001498913287866297,
  height: 0.9529914529914529}
- {id: 7, label: UNLABELED, length: 0.011341286226334428, volume: 0.0001498913287866297,
  height: 0.9572649572649571}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [0, 7]
- [1, 3]
- [1, 4]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [6, 7]
