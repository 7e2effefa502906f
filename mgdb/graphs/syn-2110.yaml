id: syn-2110
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1724874461536725, volume: 0.10216469211642533, height: 0.803896103896104}
- {id: 1, label: LEG_B, length: 0.23837220229411984, volume: 0.2375310808834284, height: 0.26099086099086083}
- {id: 2, label: HEAD, length: 0.08719457355550267, volume: 0.11971624981717127, height: 0.8953399541634834}
- {id: 3, label: BODY, length: 0.08533526650946885, volume: 0.22012578616352202, height: 0.6625923096511332}
- {id: 4, label: ARM_A, length: 0.17467993933107828, volume: 0.10421237384817902,
  height: 0.6865800865800866}
- {id: 5, label: LEG_A, length: 0.24193057215615782, volume: 0.21624981717127395,
  height: 0.2564464520986258}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
