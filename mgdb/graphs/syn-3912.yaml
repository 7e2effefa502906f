id: syn-3912
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2130
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2130
nodes:
- {id: 0, label: ARM_A, length: 0.20271630664568774, volume: 0.1039239319673229, height: 0.843551797040169}
- {id: 1, label: BODY_LEGS, length: 0.20481938318573864, volume: 0.48895138609883493,
  height: 0.5235880398671097}
- {id: 2, label: HEAD, length: 0.07877450180502203, volume: 0.10954868086246151, height: 0.8248062015503876}
- {id: 3, label: ARM_B, length: 0.17638074428271017, volume: 0.09428150528994242,
  height: 0.8336006415396952}
- {id: 4, label: LEG_B, length: 0.16684024244919227, volume: 0.10780768715682337,
  height: 0.1489825581395349}
- {id: 5, label: LEG_A, length: 0.17046882163164911, volume: 0.09548680862461498,
  height: 0.14305849189570125}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
