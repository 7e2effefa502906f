id: syn-4090
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 330
nodes:
- {id: 0, label: LEG_B, length: 0.27996168568468094, volume: 0.14293125810635537,
  height: 0.21603688708951868}
- {id: 1, label: BODY_LEGS, length: 0.18663792536461019, volume: 0.4328145265888456,
  height: 0.6278885723330166}
- {id: 2, label: LEG_A, length: 0.2721575070846414, volume: 0.14863813229571982, height: 0.21300044984255506}
- {id: 3, label: HEAD_UPARM, length: 0.10605289971108821, volume: 0.1776913099870298,
  height: 0.8974358974358974}
- {id: 4, label: ARM_A, length: 0.15518998215497914, volume: 0.09792477302204929,
  height: 0.7377622377622377}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
