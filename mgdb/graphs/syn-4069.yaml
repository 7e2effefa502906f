id: syn-4069
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2340
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2340
nodes:
- {id: 0, label: ARM_B, length: 0.15569847410145737, volume: 0.08445022771633051,
  height: 0.8073684210526315}
- {id: 1, label: LEG_B, length: 0.18939451047315553, volume: 0.15328562134027326,
  height: 0.19120065789473686}
- {id: 2, label: BODY_LEGS, length: 0.1550223261608433, volume: 0.37957059206245936,
  height: 0.5592105263157895}
- {id: 3, label: UNLABELED, length: 0.01307519511643636, volume: 0.008978529603122967,
  height: 0.7368421052631579}
- {id: 4, label: HEAD, length: 0.08568400248106822, volume: 0.11047495120364346, height: 0.8486842105263158}
- {id: 5, label: LEG_A, length: 0.2049627621647535, volume: 0.1564085881587508, height: 0.179953560371517}
- {id: 6, label: ARM_A, length: 0.1961627295022859, volume: 0.10683148991541966, height: 0.8425164473684211}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
