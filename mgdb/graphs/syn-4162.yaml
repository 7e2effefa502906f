id: syn-4162
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 900
nodes:
- {id: 0, label: LEG_A, length: 0.22862543903021026, volume: 0.2590496248519152, height: 0.2607358188753538}
- {id: 1, label: ARM_A, length: 0.10751030624118457, volume: 0.08411214953271028,
  height: 0.8236331569664904}
- {id: 2, label: BODY, length: 0.0798876728592144, volume: 0.18770567329208895, height: 0.6902872260015118}
- {id: 3, label: LOWARM_A, length: 0.06995524697201788, volume: 0.03343425036198499,
  height: 0.7393162393162394}
- {id: 4, label: UNLABELED, length: 0.027395079714603095, volume: 0.009872318020271158,
  height: 0.738095238095238}
- {id: 5, label: UNLABELED, length: 0.014325058624248793, volume: 0.004212189021982361,
  height: 0.8227513227513227}
- {id: 6, label: HEAD, length: 0.07588952132105266, volume: 0.11465051994208239, height: 0.9285714285714284}
- {id: 7, label: LEG_B, length: 0.21223005988837068, volume: 0.22140318546794785,
  height: 0.2716049382716049}
- {id: 8, label: UNLABELED, length: 0.041287767172201964, volume: 0.00644991443991049,
  height: 0.7843915343915343}
- {id: 9, label: ARM_B, length: 0.09166803951843375, volume: 0.06976438067658286,
  height: 0.8207282913165267}
- {id: 10, label: UNLABELED, length: 0.025291717190968066, volume: 0.006581545346847439,
  height: 0.7519841269841269}
- {id: 11, label: UNLABELED, length: 0.025934091467493935, volume: 0.0027642490456759243,
  height: 0.7619047619047619}
edges:
- [0, 2]
- [0, 7]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 8]
- [1, 10]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 5]
- [3, 9]
- [3, 10]
- [4, 8]
- [4, 10]
- [5, 6]
- [5, 9]
- [6, 9]
- [8, 10]
- [8, 11]
- [9, 10]
