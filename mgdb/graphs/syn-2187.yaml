id: syn-2187
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 0
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.08749704285280784, volume: 0.1485112825319011, height: 0.6973684210526316}
- {id: 1, label: ARM_A, length: 0.2118072330670544, volume: 0.09898349073606806, height: 0.7557565789473684}
- {id: 2, label: LEG_B, length: 0.17562338197222815, volume: 0.08535794102804413,
  height: 0.143953634085213}
- {id: 3, label: HEAD_UPARM, length: 0.11919210132215696, volume: 0.19385768870304954,
  height: 0.8822714681440441}
- {id: 4, label: BODY_LEGS, length: 0.1429178954387731, volume: 0.29442722226227386,
  height: 0.4733028222730739}
- {id: 5, label: LEG_A, length: 0.1733453206616371, volume: 0.08550212673924015, height: 0.14684860298895386}
- {id: 6, label: LOWARM_A, length: 0.08961702468534248, volume: 0.09336024799942326,
  height: 0.6022267206477733}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
