id: syn-0930
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1924137186733594, volume: 0.09166299073665637, height: 0.8283105022831049}
- {id: 1, label: LEG_A, length: 0.14590394147191418, volume: 0.07190119100132333,
  height: 0.125670041691483}
- {id: 2, label: BODY_LEGS, length: 0.20914017111255503, volume: 0.5116012351124835,
  height: 0.5139523084728564}
- {id: 3, label: LEG_B, length: 0.12025688569661788, volume: 0.06219673577415085,
  height: 0.14452054794520547}
- {id: 4, label: UNLABELED, length: 0.01887494286587893, volume: 0.008734009704455226,
  height: 0.7792998477929985}
- {id: 5, label: HEAD, length: 0.10508430860233034, volume: 0.12333480370533743, height: 0.903303787268332}
- {id: 6, label: ARM_A, length: 0.20832603157734422, volume: 0.13056903396559327,
  height: 0.8303367579908677}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
