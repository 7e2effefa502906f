id: syn-4274
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_B, length: 0.15523005851924018, volume: 0.09769140472153384,
  height: 0.7002898550724638}
- {id: 1, label: BODY, length: 0.028021441455034678, volume: 0.02595539324377201,
  height: 0.7911111111111112}
- {id: 2, label: HEAD_UPARM, length: 0.09180651195813423, volume: 0.17751402112951611,
  height: 0.9066666666666664}
- {id: 3, label: LEG_B, length: 0.23120701657732548, volume: 0.14855875831485588,
  height: 0.22666666666666668}
- {id: 4, label: BODY_LEGS, length: 0.15243361162232702, volume: 0.33611582105125865,
  height: 0.6133333333333333}
- {id: 5, label: LEG_A, length: 0.22300147870614392, volume: 0.14281987739663493,
  height: 0.2154954954954955}
- {id: 6, label: ARM_A, length: 0.11829988116179439, volume: 0.0713447241424286, height: 0.6813333333333333}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
