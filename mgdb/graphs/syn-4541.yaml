id: syn-4541
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 15
nodes:
- {id: 0, label: ARM_B, length: 0.20909518487876141, volume: 0.09828252854959088,
  height: 0.8210260396424406}
- {id: 1, label: LEG_B, length: 0.20013334605376576, volume: 0.20285945508497438,
  height: 0.2540751240255138}
- {id: 2, label: BODY_LEGS, length: 0.10804746017446697, volume: 0.2764139915475227,
  height: 0.5251004016064258}
- {id: 3, label: HEAD, length: 0.08825244977132395, volume: 0.12220124089560293, height: 0.7457831325301206}
- {id: 4, label: LEG_A, length: 0.21435476861552039, volume: 0.18874201960255374,
  height: 0.20038046924540265}
- {id: 5, label: ARM_A, length: 0.1801167905061613, volume: 0.11150076431975543, height: 0.7923838209982788}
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
