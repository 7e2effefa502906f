id: syn-4079
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 0
nodes:
- {id: 0, label: ARM_B, length: 0.19246254837710472, volume: 0.10427875992826033,
  height: 0.8367626886145406}
- {id: 1, label: BODY_LEGS, length: 0.3301121134902893, volume: 0.16922879836023572,
  height: 0.14011365863217712}
- {id: 2, label: BODY_LEGS, length: 0.1758299046168808, volume: 0.5117858057904177,
  height: 0.5497076023391813}
- {id: 3, label: HEAD, length: 0.08911757555867071, volume: 0.11555213937996414, height: 0.9005083514887435}
- {id: 4, label: ARM_A, length: 0.21247785795705443, volume: 0.09915449654112223,
  height: 0.8388730610952835}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
