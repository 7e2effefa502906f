id: syn-4478
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 375
nodes:
- {id: 0, label: BODY_LEGS, length: 0.29023794439055867, volume: 0.2929391861811058,
  height: 0.302991452991453}
- {id: 1, label: LEG_A, length: 0.20034151823472096, volume: 0.22313240138901252,
  height: 0.42478632478632466}
- {id: 2, label: LOWBODY, length: 0.06021338217093054, volume: 0.1190454990650877,
  height: 0.714102564102564}
- {id: 3, label: BODY, length: 0.03392536632224454, volume: 0.04167037663609652, height: 0.8}
- {id: 4, label: ARM_B, length: 0.17923172375765978, volume: 0.11673047814086011,
  height: 0.7267692307692307}
- {id: 5, label: HEAD, length: 0.08260521945245292, volume: 0.1293740539577954, height: 0.9153846153846154}
- {id: 6, label: ARM_A, length: 0.15344484567143254, volume: 0.07710800463004183,
  height: 0.7919732441471569}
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
