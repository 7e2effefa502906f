id: syn-2684
topology: ARM*2+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: legs_together
nodes:
- {id: 0, label: UNLABELED, length: 0.027290639250518545, volume: 0.0005098399102681758,
  height: 0.8260416666666667}
- {id: 1, label: ARM_B, length: 0.21107135339044092, volume: 0.08748852860201897,
  height: 0.8546568627450981}
- {id: 2, label: BODY_LEGS, length: 0.3849544745090768, volume: 0.7210156011012542,
  height: 0.38339285714285704}
- {id: 3, label: HEAD, length: 0.13832154020900414, volume: 0.10421127765881513, height: 0.9390624999999998}
- {id: 4, label: ARM_A, length: 0.21107135339044095, volume: 0.08626491281737535,
  height: 0.854656862745098}
- {id: 5, label: UNLABELED, length: 0.027290639250518535, volume: 0.0005098399102681758,
  height: 0.8260416666666667}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
