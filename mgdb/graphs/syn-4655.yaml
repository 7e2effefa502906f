id: syn-4655
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 465
nodes:
- {id: 0, label: ARM_A, length: 0.1921466170648712, volume: 0.10250984970086094, height: 0.7526395173453997}
- {id: 1, label: HEAD, length: 0.08633197019967233, volume: 0.11608054866481833, height: 0.8974358974358974}
- {id: 2, label: UNLABELED, length: 0.014393370416040087, volume: 0.005399095286735736,
  height: 0.782051282051282}
- {id: 3, label: BODY_LEGS, length: 0.10234427312015439, volume: 0.27593754560046696,
  height: 0.6346153846153846}
- {id: 4, label: ARM_B, length: 0.17389352584365173, volume: 0.0949219320005837, height: 0.7811671087533157}
- {id: 5, label: LEG_A, length: 0.2265000132780849, volume: 0.2115132058952284, height: 0.23255813953488366}
- {id: 6, label: LEG_B, length: 0.20439023007752538, volume: 0.193637822851306, height: 0.25224358974358974}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
