id: syn-3017
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.034139835193858395, volume: 0.0032711808963035655,
  height: 0.5787037037037037}
- {id: 1, label: UNLABELED, length: 0.018335697773060215, volume: 0.0010631337912986587,
  height: 0.6091269841269842}
- {id: 2, label: ARM_B, length: 0.16503768368650176, volume: 0.10950278050376185,
  height: 0.750462962962963}
- {id: 3, label: HEAD, length: 0.09716971077197939, volume: 0.1310925744193654, height: 0.8925438596491226}
- {id: 4, label: BODY_LEGS, length: 0.15424626376187822, volume: 0.43588485443245006,
  height: 0.5954301075268819}
- {id: 5, label: ARM_A, length: 0.19414664988758687, volume: 0.10950278050376185,
  height: 0.7658163265306124}
- {id: 6, label: LEG_A, length: 0.18993624409417914, volume: 0.1113837095191364, height: 0.20334620334620332}
- {id: 7, label: LEG_B, length: 0.14698791483095608, volume: 0.09829898593392214,
  height: 0.26877289377289376}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
