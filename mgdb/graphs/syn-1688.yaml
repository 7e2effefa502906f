id: syn-1688
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: a_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17461391074011112, volume: 0.10395426393520724,
  height: 0.7359307359307359}
- {id: 1, label: LEG_B, length: 0.24951925832354324, volume: 0.2514530728918532, height: 0.26785714285714285}
- {id: 2, label: BODY, length: 0.07593383552017759, volume: 0.18856598380181036, height: 0.6760886172650878}
- {id: 3, label: HEAD, length: 0.07620279429666331, volume: 0.11110052405907574, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.24911629037939356, volume: 0.24192472606002857,
  height: 0.26785714285714285}
- {id: 5, label: ARM_A, length: 0.17461391074011123, volume: 0.10300142925202477,
  height: 0.7359307359307359}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
