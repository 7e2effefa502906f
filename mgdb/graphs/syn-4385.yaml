id: syn-4385
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1440
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1440
nodes:
- {id: 0, label: ARM_B, length: 0.1871465702566344, volume: 0.09253005538295285, height: 0.8665271132376394}
- {id: 1, label: LEG_B, length: 0.24114635781451504, volume: 0.24165878697825208,
  height: 0.2719298245614035}
- {id: 2, label: BODY, length: 0.06590901899054988, volume: 0.18533027151154938, height: 0.6786595394736843}
- {id: 3, label: LEG_A, length: 0.2466078652294282, volume: 0.25638254761583146, height: 0.2663802363050483}
- {id: 4, label: HEAD, length: 0.08472756841178757, volume: 0.12170741591246792, height: 0.9006990131578948}
- {id: 5, label: ARM_A, length: 0.1744626192970848, volume: 0.10239092259894637, height: 0.7959529505582138}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
