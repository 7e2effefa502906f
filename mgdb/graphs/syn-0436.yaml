id: syn-0436
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17564811123219484, volume: 0.10460953233385548,
  height: 0.7862745098039214}
- {id: 1, label: LEG_B, length: 0.2519338807402896, volume: 0.2388677556500336, height: 0.27493606138107407}
- {id: 2, label: BODY, length: 0.08635210618055969, volume: 0.20575072723204302, height: 0.698529411764706}
- {id: 3, label: UNLABELED, length: 0.01901472836453638, volume: 0.008614902662788098,
  height: 0.8308823529411765}
- {id: 4, label: HEAD, length: 0.07028127668709874, volume: 0.11993734616245248, height: 0.9276960784313727}
- {id: 5, label: LEG_A, length: 0.24975567260796988, volume: 0.23372119042291342,
  height: 0.2941176470588235}
- {id: 6, label: ARM_A, length: 0.147014224187351, volume: 0.08849854553591409, height: 0.8585972850678733}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
