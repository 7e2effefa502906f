id: syn-4105
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 480
nodes:
- {id: 0, label: ARM_B, length: 0.16007262131716707, volume: 0.10855896317207751,
  height: 0.7174358974358975}
- {id: 1, label: BODY_LEGS, length: 0.18143285095822634, volume: 0.46682920569742076,
  height: 0.5641025641025642}
- {id: 2, label: BODY, length: 0.02796759391078495, volume: 0.04157577312973181, height: 0.7965811965811965}
- {id: 3, label: HEAD, length: 0.0900168516552952, volume: 0.10406775311176697, height: 0.9163614163614164}
- {id: 4, label: LEG_B, length: 0.14840517279448995, volume: 0.09213396638008468,
  height: 0.1987179487179487}
- {id: 5, label: LEG_A, length: 0.18505265195009513, volume: 0.09636853586552034,
  height: 0.1807692307692308}
- {id: 6, label: LEG_A, length: 0.03138603198895743, volume: 0.011420505581932503,
  height: 0.01923076923076924}
- {id: 7, label: ARM_A, length: 0.1578116929901134, volume: 0.07404080585140511, height: 0.7332621082621082}
- {id: 8, label: UNLABELED, length: 0.01785453243487046, volume: 0.00500449121006031,
  height: 0.01923076923076923}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 7]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [6, 8]
