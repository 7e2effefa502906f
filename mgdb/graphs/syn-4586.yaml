id: syn-4586
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_B, length: 0.17236010136087, volume: 0.11176015806202216, height: 0.7331081081081081}
- {id: 1, label: BODY_LEGS, length: 0.1047114329248707, volume: 0.2636371445752083,
  height: 0.6285035035035036}
- {id: 2, label: HEAD_UPARM, length: 0.10420182315144849, volume: 0.14689459668413368,
  height: 0.8780227596017068}
- {id: 3, label: ARM_A, length: 0.1758236888359558, volume: 0.0969847951206941, height: 0.703426640926641}
- {id: 4, label: LEG_B, length: 0.22883974787406097, volume: 0.19018984623314147,
  height: 0.2502370791844476}
- {id: 5, label: LEG_A, length: 0.2140632058527941, volume: 0.19053345932480026, height: 0.25664125664125664}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
