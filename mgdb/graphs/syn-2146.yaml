id: syn-2146
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16661177150281917, volume: 0.08101535187718498,
  height: 0.8829493087557604}
- {id: 1, label: HEAD, length: 0.07194730773205213, volume: 0.1206110351117191, height: 0.8928571428571429}
- {id: 2, label: BODY, length: 0.05867831463684841, volume: 0.03868369053047575, height: 0.7455357142857143}
- {id: 3, label: UNLABELED, length: 0.021057822802279084, volume: 0.009651922784617724,
  height: 0.7616071428571428}
- {id: 4, label: LOWBODY, length: 0.058153682648664905, volume: 0.13672290621675026,
  height: 0.6299450549450549}
- {id: 5, label: LEG_B, length: 0.22627823516889212, volume: 0.23962608299133606,
  height: 0.2728222996515679}
- {id: 6, label: ARM_A, length: 0.18544033278703562, volume: 0.12220702234382125,
  height: 0.8916023166023167}
- {id: 7, label: LEG_A, length: 0.2118325327214086, volume: 0.25148198814409484, height: 0.2609756097560975}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
