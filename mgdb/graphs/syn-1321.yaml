id: syn-1321
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16658437961044958, volume: 0.08774834437086092,
  height: 0.7981898238747553}
- {id: 1, label: LEG_B, length: 0.24403869680044196, volume: 0.2330298013245033, height: 0.26900933095096274}
- {id: 2, label: HEAD, length: 0.07836551288867351, volume: 0.11837748344370862, height: 0.909491193737769}
- {id: 3, label: BODY, length: 0.08623551223147086, volume: 0.2134381898454746, height: 0.6856925418569254}
- {id: 4, label: LEG_A, length: 0.24977051668304479, volume: 0.2544150110375276, height: 0.2758185174390362}
- {id: 5, label: ARM_A, length: 0.17500538178591918, volume: 0.09299116997792495,
  height: 0.8295973432959736}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
