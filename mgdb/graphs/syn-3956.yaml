id: syn-3956
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3450
nodes:
- {id: 0, label: ARM_B, length: 0.15877467834215184, volume: 0.1103786997544268, height: 0.7256493506493505}
- {id: 1, label: LEG_B, length: 0.233747388189388, volume: 0.16815303089052605, height: 0.21106535740682084}
- {id: 2, label: BODY, length: 0.039335913543376205, volume: 0.0550601008142691, height: 0.772005772005772}
- {id: 3, label: HEAD_UPARM, length: 0.1026389747136094, volume: 0.15328938865193228,
  height: 0.9025974025974025}
- {id: 4, label: BODY_LEGS, length: 0.12208210400098175, volume: 0.26586532247641204,
  height: 0.6038961038961038}
- {id: 5, label: LEG_A, length: 0.23093525213848282, volume: 0.16143207961742276,
  height: 0.26758658008658004}
- {id: 6, label: ARM_A, length: 0.11248568907201008, volume: 0.08582137779501099,
  height: 0.6418951418951417}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
