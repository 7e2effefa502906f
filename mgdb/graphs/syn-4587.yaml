id: syn-4587
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_A, length: 0.11412172092773293, volume: 0.08654970760233917,
  height: 0.7141233766233765}
- {id: 1, label: LEG_B, length: 0.25634815014438606, volume: 0.23296783625730993,
  height: 0.266421568627451}
- {id: 2, label: HEAD_UPARM, length: 0.10538274404976976, volume: 0.16096491228070176,
  height: 0.8922619047619048}
- {id: 3, label: BODY, length: 0.0793051636212187, volume: 0.1557748538011696, height: 0.6579081632653062}
- {id: 4, label: LEG_A, length: 0.2634112478102671, volume: 0.23530701754385963, height: 0.27075}
- {id: 5, label: ARM_A, length: 0.0485685040564121, volume: 0.03545321637426901, height: 0.7960714285714285}
- {id: 6, label: ARM_B, length: 0.13286246939021334, volume: 0.09298245614035086,
  height: 0.7388736263736264}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
