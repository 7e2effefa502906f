id: syn-2104
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together_a
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.22787222970674356, volume: 0.10793650793650793,
  height: 0.7469937469937469}
- {id: 1, label: BODY_LEGS, length: 0.4143487337108942, volume: 0.6575207860922146,
  height: 0.3529169243454958}
- {id: 2, label: HEAD, length: 0.1299068068756187, volume: 0.1275132275132275, height: 0.8888888888888888}
- {id: 3, label: ARM_A, length: 0.22787222970674362, volume: 0.10702947845804987,
  height: 0.7469937469937469}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
