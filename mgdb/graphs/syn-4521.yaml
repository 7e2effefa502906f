id: syn-4521
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 555
nodes:
- {id: 0, label: UNLABELED, length: 0.02192046642373517, volume: 0.001232719908426521,
  height: 0.5234375}
- {id: 1, label: UNLABELED, length: 0.03653411070622529, volume: 0.0018490798626397817,
  height: 0.5078125}
- {id: 2, label: ARM_B, length: 0.17566038587172406, volume: 0.09491943294884213,
  height: 0.688125}
- {id: 3, label: HEAD, length: 0.08827673608692353, volume: 0.11798890552082418, height: 0.9058493589743588}
- {id: 4, label: BODY, length: 0.02568888190715266, volume: 0.026943735141322537,
  height: 0.7760416666666666}
- {id: 5, label: BODY_LEGS, length: 0.18221150338305886, volume: 0.4644712512107071,
  height: 0.546875}
- {id: 6, label: LEG_B, length: 0.1524687012659207, volume: 0.1238002993748349, height: 0.18562499999999996}
- {id: 7, label: ARM_A, length: 0.15807483464619346, volume: 0.07686889143259665,
  height: 0.7868923611111112}
- {id: 8, label: LEG_A, length: 0.15916437970906622, volume: 0.0919256845998063, height: 0.19389204545454547}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
