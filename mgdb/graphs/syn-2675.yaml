id: syn-2675
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1620423908178792, volume: 0.10573927027841995, height: 0.6571180555555555}
- {id: 1, label: LEG_B, length: 0.24601505223369804, volume: 0.2538948638054076, height: 0.24558423913043476}
- {id: 2, label: BODY, length: 0.07619428541900168, volume: 0.19107447984722084, height: 0.60302734375}
- {id: 3, label: HEAD, length: 0.07967041090191984, volume: 0.10855362347974672, height: 0.88134765625}
- {id: 4, label: LEG_A, length: 0.25215850261326067, volume: 0.2547994773344055, height: 0.24524456521739127}
- {id: 5, label: ARM_A, length: 0.18391935801424056, volume: 0.08593828525479949,
  height: 0.6148200757575758}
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
