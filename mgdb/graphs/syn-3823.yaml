id: syn-3823
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2190
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2190
nodes:
- {id: 0, label: ARM_B, length: 0.19217059596833613, volume: 0.09987179487179487,
  height: 0.731780167264038}
- {id: 1, label: LEG_B, length: 0.19483857173921626, volume: 0.13282051282051283,
  height: 0.20218894009216587}
- {id: 2, label: HEAD, length: 0.09912652757133474, volume: 0.1141025641025641, height: 0.8940092165898615}
- {id: 3, label: BODY_LEGS, length: 0.163879806860841, volume: 0.4023076923076923,
  height: 0.5894428152492667}
- {id: 4, label: LEG_A, length: 0.17100879149021533, volume: 0.1392307692307692, height: 0.22580645161290325}
- {id: 5, label: ARM_A, length: 0.1789757063700565, volume: 0.11166666666666666, height: 0.7543424317617866}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
