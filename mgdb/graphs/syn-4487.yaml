id: syn-4487
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1995
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1995
nodes:
- {id: 0, label: ARM_B, length: 0.184841647008021, volume: 0.08883490934328099, height: 0.83125}
- {id: 1, label: LEG_B, length: 0.20650981616957517, volume: 0.25852346664353254,
  height: 0.27499999999999997}
- {id: 2, label: UNLABELED, length: 0.013912382385588425, volume: 0.005725687516266157,
  height: 0.6874999999999999}
- {id: 3, label: HEAD, length: 0.09370844348890126, volume: 0.10401665654550186, height: 0.7999999999999999}
- {id: 4, label: BODY, length: 0.07106422552390868, volume: 0.16092652034354124, height: 0.5874999999999999}
- {id: 5, label: LEG_A, length: 0.23185621854134728, volume: 0.2382233018131344, height: 0.24880952380952373}
- {id: 6, label: ARM_A, length: 0.15076340905684468, volume: 0.1274399236574998, height: 0.7769999999999999}
- {id: 7, label: LOWARM_A, length: 0.04734385782581355, volume: 0.016309534137242995,
  height: 0.95}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 6]
- [6, 7]
