id: syn-4378
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1230
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1230
nodes:
- {id: 0, label: ARM_A, length: 0.1615449044780517, volume: 0.09775051124744376, height: 0.7769007062733696}
- {id: 1, label: HEAD, length: 0.08305218576462571, volume: 0.11956373551465577, height: 0.825301204819277}
- {id: 2, label: BODY, length: 0.09660575562352999, volume: 0.20899795501022495, height: 0.6144578313253013}
- {id: 3, label: UNLABELED, length: 0.013342015114685317, volume: 0.006543967280163599,
  height: 0.7228915662650602}
- {id: 4, label: LEG_A, length: 0.2492463719543196, volume: 0.2512610770279482, height: 0.2538152610441766}
- {id: 5, label: ARM_B, length: 0.1474753192593485, volume: 0.08670756646216768, height: 0.8554216867469879}
- {id: 6, label: LEG_B, length: 0.24873344780543916, volume: 0.22917518745739604,
  height: 0.23820281124497988}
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
