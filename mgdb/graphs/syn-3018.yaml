id: syn-3018
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15495121697672806, volume: 0.09318467104777375,
  height: 0.8027393753200205}
- {id: 1, label: LOWBODY, length: 0.08659805291584635, volume: 0.24832016539909915,
  height: 0.6726190476190476}
- {id: 2, label: LEG_B, length: 0.2369240711482737, volume: 0.22424868935981687, height: 0.29710144927536225}
- {id: 3, label: BODY, length: 0.01932856418104216, volume: 0.011297349184080336,
  height: 0.8045634920634921}
- {id: 4, label: HEAD, length: 0.07579724217579908, volume: 0.1013807871224987, height: 0.916137566137566}
- {id: 5, label: ARM_A, length: 0.17958929365457216, volume: 0.09480912648600752,
  height: 0.7550505050505051}
- {id: 6, label: LEG_A, length: 0.2468115589477384, volume: 0.2267592114007236, height: 0.2742954324586978}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
