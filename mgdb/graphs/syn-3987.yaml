id: syn-3987
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4380
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4380
nodes:
- {id: 0, label: ARM_A, length: 0.11852558170011157, volume: 0.09267408749676419,
  height: 0.6558441558441557}
- {id: 1, label: ARM_B, length: 0.02546697041090804, volume: 0.0407714211752524, height: 0.7867965367965366}
- {id: 2, label: BODY_LEGS, length: 0.15339934110363818, volume: 0.32487703857105876,
  height: 0.6103896103896104}
- {id: 3, label: HEAD_UPARM, length: 0.09388269883000605, volume: 0.1608853222883769,
  height: 0.9085137085137084}
- {id: 4, label: LEG_A, length: 0.21792946798921894, volume: 0.14871861247734922,
  height: 0.23487940630797774}
- {id: 5, label: ARM_A, length: 0.13144631002099652, volume: 0.08102511001812064,
  height: 0.7240829346092503}
- {id: 6, label: LEG_B, length: 0.2593496299451207, volume: 0.15104840797307795, height: 0.20979020979020974}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
