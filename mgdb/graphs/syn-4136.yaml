id: syn-4136
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_B, length: 0.2019889791780833, volume: 0.10873169383807682, height: 0.7623873873873875}
- {id: 1, label: HEAD, length: 0.07263206317233027, volume: 0.11273832550428295, height: 0.9024691358024692}
- {id: 2, label: BODY, length: 0.07690371331192628, volume: 0.20364741641337386, height: 0.6597222222222222}
- {id: 3, label: UNLABELED, length: 0.013547794048799498, volume: 0.00787510361978447,
  height: 0.7808641975308641}
- {id: 4, label: LEG_B, length: 0.2248448574952219, volume: 0.24868748273003594, height: 0.2728174603174604}
- {id: 5, label: ARM_A, length: 0.16381608048951476, volume: 0.08800773694390715,
  height: 0.8905864197530862}
- {id: 6, label: LEG_A, length: 0.2462665123041241, volume: 0.23031224095053882, height: 0.27551679586563305}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
