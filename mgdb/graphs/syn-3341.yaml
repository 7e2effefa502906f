id: syn-3341
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.02241777962929045, volume: 0.0005581395348837209,
  height: 0.5609756097560975}
- {id: 1, label: UNLABELED, length: 0.022662980303346503, volume: 0.0009302325581395348,
  height: 0.5573170731707316}
- {id: 2, label: UNLABELED, length: 0.01369233909357656, volume: 0.0013643410852713176,
  height: 0.5833333333333333}
- {id: 3, label: ARM_B, length: 0.14817655419174128, volume: 0.10958139534883721,
  height: 0.7319175777964676}
- {id: 4, label: UNLABELED, length: 0.017334314032080092, volume: 0.0007441860465116279,
  height: 0.5792682926829268}
- {id: 5, label: HEAD, length: 0.08403166187588819, volume: 0.13184496124031006, height: 0.88992297817715}
- {id: 6, label: LEG_B, length: 0.24091978475855755, volume: 0.2826666666666666, height: 0.2922046867527499}
- {id: 7, label: BODY, length: 0.06974104857852247, volume: 0.15826356589147286, height: 0.6772103658536587}
- {id: 8, label: LEG_A, length: 0.18908203128683462, volume: 0.20775193798449612,
  height: 0.4727736812251844}
- {id: 9, label: ARM_A, length: 0.13458722239402818, volume: 0.10282170542635657,
  height: 0.7574796747967479}
- {id: 10, label: UNLABELED, length: 0.022359496109616572, volume: 0.0006821705426356588,
  height: 0.5853658536585366}
- {id: 11, label: UNLABELED, length: 0.018832105495031563, volume: 0.0015503875968992248,
  height: 0.5983739837398375}
- {id: 12, label: UNLABELED, length: 0.01616268225148616, volume: 0.00124031007751938,
  height: 0.6046747967479675}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [3, 9]
- [5, 7]
- [5, 9]
- [6, 7]
- [6, 8]
- [7, 8]
- [7, 9]
- [9, 11]
- [9, 12]
- [10, 12]
- [11, 12]
