id: syn-3756
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.13763590719705238, volume: 0.08846103811630025,
  height: 0.7148437499999999}
- {id: 1, label: LEG_B, length: 0.22679346020682709, volume: 0.17015740861194223,
  height: 0.22032828282828285}
- {id: 2, label: HEAD, length: 0.09999708265503598, volume: 0.14465981527253804, height: 0.8984374999999999}
- {id: 3, label: BODY, length: 0.02100276749055499, volume: 0.01470014309873813, height: 0.7795138888888887}
- {id: 4, label: BODY_LEGS, length: 0.12844543836058828, volume: 0.30701183816833616,
  height: 0.6171875}
- {id: 5, label: LEG_A, length: 0.23706276516538605, volume: 0.1601404969428906, height: 0.2077380952380952}
- {id: 6, label: ARM_A, length: 0.14906257892455524, volume: 0.11486925978925458,
  height: 0.7199900793650793}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
