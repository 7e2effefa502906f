id: syn-0189
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.19608523388081617, volume: 0.1075863113264688, height: 0.8100824350031706}
- {id: 1, label: LEG_B, length: 0.22011674285619312, volume: 0.24008176862507571,
  height: 0.4130808950086058}
- {id: 2, label: BODY, length: 0.07641067757602964, volume: 0.18178376741368865, height: 0.6813922356091031}
- {id: 3, label: HEAD, length: 0.07904335565133273, volume: 0.11614173228346455, height: 0.9029057406094968}
- {id: 4, label: LEG_A, length: 0.25219736694949574, volume: 0.24803149606299213,
  height: 0.2677881336667424}
- {id: 5, label: ARM_A, length: 0.17614662308613258, volume: 0.10637492428831011,
  height: 0.8158347676419965}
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
