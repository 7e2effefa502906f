id: syn-4481
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2175
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2175
nodes:
- {id: 0, label: ARM_B, length: 0.14229370665478513, volume: 0.105799439585633, height: 0.7210953346855984}
- {id: 1, label: BODY_LEGS, length: 0.41214112083244836, volume: 0.2639042200900059,
  height: 0.18852828487716924}
- {id: 2, label: BODY, length: 0.022441976915831833, volume: 0.013415980300585887,
  height: 0.760536398467433}
- {id: 3, label: BODY_LEGS, length: 0.15412374970135342, volume: 0.35722170332003056,
  height: 0.5770114942528736}
- {id: 4, label: HEAD, length: 0.11001963301735676, volume: 0.16090685233930543, height: 0.8956675508399647}
- {id: 5, label: ARM_A, length: 0.15897981287822457, volume: 0.09875180436443916,
  height: 0.7433908045977015}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
