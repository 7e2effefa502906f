id: syn-4038
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1590
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1590
nodes:
- {id: 0, label: ARM_B, length: 0.1794668735664, volume: 0.09917248513059218, height: 0.7893678160919542}
- {id: 1, label: LEG_B, length: 0.24131281059387974, volume: 0.2508404447892423, height: 0.24576719576719583}
- {id: 2, label: HEAD, length: 0.0936123116490846, volume: 0.11442979053529868, height: 0.8567708333333335}
- {id: 3, label: BODY, length: 0.06843663903300291, volume: 0.16925265063356607, height: 0.5844017094017094}
- {id: 4, label: ARM_A, length: 0.16823142867557359, volume: 0.08326868373416085,
  height: 0.834259259259259}
- {id: 5, label: LEG_A, length: 0.24893993648205912, volume: 0.2830359451771399, height: 0.2501262626262626}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
