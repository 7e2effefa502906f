id: syn-4149
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 510
nodes:
- {id: 0, label: ARM_B, length: 0.1841713488150754, volume: 0.09368131868131868, height: 0.7094949494949495}
- {id: 1, label: LEG_B, length: 0.2334460590502624, volume: 0.24505494505494504, height: 0.2165853658536586}
- {id: 2, label: BODY, length: 0.08716063493109145, volume: 0.19766483516483516, height: 0.5808333333333334}
- {id: 3, label: HEAD, length: 0.07700440488280291, volume: 0.1201923076923077, height: 0.799111111111111}
- {id: 4, label: LEG_A, length: 0.23746857618942688, volume: 0.24752747252747254,
  height: 0.22790697674418606}
- {id: 5, label: ARM_A, length: 0.1807489761313409, volume: 0.09587912087912089, height: 0.8271111111111112}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
