id: syn-3339
topology: ARM+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2686026661373669, volume: 0.26473154557617357, height: 0.3056057866184449}
- {id: 1, label: ARM_A, length: 0.1719073963162902, volume: 0.09941248327613286, height: 0.7381153305203939}
- {id: 2, label: LEG_A, length: 0.2489065142964904, volume: 0.20638706299808043, height: 0.2974683544303797}
- {id: 3, label: UNLABELED, length: 0.01337983131005021, volume: 0.0047117677854691415,
  height: 0.6075949367088608}
- {id: 4, label: HEAD_UPARM, length: 0.09344666480190264, volume: 0.17863998603920656,
  height: 0.906909282700422}
- {id: 5, label: LOWARM_A, length: 0.12632805152653986, volume: 0.08452097027514398,
  height: 0.6103467253714916}
- {id: 6, label: BODY_UPARM, length: 0.07742887561135973, volume: 0.1615961840497935,
  height: 0.7154535864978904}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
