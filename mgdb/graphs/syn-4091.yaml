id: syn-4091
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 0
nodes:
- {id: 0, label: ARM_B, length: 0.19619388945582533, volume: 0.10674736028843679,
  height: 0.8308823529411764}
- {id: 1, label: BODY_LEGS, length: 0.33217560160577086, volume: 0.16456348184393513,
  height: 0.1331967213114754}
- {id: 2, label: BODY_LEGS, length: 0.18921005074057456, volume: 0.5028328611898017,
  height: 0.5378378378378378}
- {id: 3, label: HEAD, length: 0.09516864431274652, volume: 0.11756373937677056, height: 0.8930555555555555}
- {id: 4, label: ARM_A, length: 0.18725181388508272, volume: 0.1082925573010559, height: 0.8303030303030303}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
