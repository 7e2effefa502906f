id: syn-4402
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1680
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1680
nodes:
- {id: 0, label: BODY_LEGS, length: 0.1298860431219304, volume: 0.36376549586776863,
  height: 0.6329113924050632}
- {id: 1, label: LEG_B, length: 0.2110440248805081, volume: 0.16670971074380167, height: 0.22289029535864976}
- {id: 2, label: LEG_A, length: 0.22000579951756602, volume: 0.16012396694214878,
  height: 0.2270042194092827}
- {id: 3, label: ARM_B, length: 0.18953012286694484, volume: 0.09891528925619834,
  height: 0.8357067510548523}
- {id: 4, label: BODY, length: 0.01556027164273376, volume: 0.01575413223140496, height: 0.8087201125175809}
- {id: 5, label: HEAD, length: 0.08191657056576725, volume: 0.10911673553719009, height: 0.9113924050632911}
- {id: 6, label: ARM_A, length: 0.15205716740454947, volume: 0.0856146694214876, height: 0.7884267631103072}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
