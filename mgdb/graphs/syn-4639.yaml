id: syn-4639
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 645
nodes:
- {id: 0, label: LEG_A, length: 0.07244630041344452, volume: 0.026049822064056937,
  height: 0.08450704225352115}
- {id: 1, label: LEG_B, length: 0.13355531685018268, volume: 0.09999999999999999,
  height: 0.34507042253521125}
- {id: 2, label: LEG_A, length: 0.17242636649629395, volume: 0.1488256227758007, height: 0.33494718309859156}
- {id: 3, label: BODY_LEGS, length: 0.14373909215016256, volume: 0.38384341637010677,
  height: 0.6928494041170098}
- {id: 4, label: ARM_A, length: 0.21043442990538755, volume: 0.10953736654804269,
  height: 0.7577464788732395}
- {id: 5, label: ARM_B, length: 0.1676930431333951, volume: 0.10854092526690391, height: 0.7645875251509056}
- {id: 6, label: HEAD, length: 0.09970545105113364, volume: 0.12320284697508896, height: 0.9179784589892297}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
