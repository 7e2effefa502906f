id: syn-0007
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1485727054853474, volume: 0.10848549946294306, height: 0.7165404040404042}
- {id: 1, label: LEG_B, length: 0.25351109762168694, volume: 0.23047414454503604,
  height: 0.2643405600722674}
- {id: 2, label: BODY, length: 0.08651829881765359, volume: 0.21021942611631114, height: 0.660011574074074}
- {id: 3, label: HEAD, length: 0.08712665797123964, volume: 0.11293539972379928, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.2654816879285792, volume: 0.24597207303974217, height: 0.2534979423868312}
- {id: 5, label: ARM_A, length: 0.1587895521754934, volume: 0.09191345711216817, height: 0.7040598290598289}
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
