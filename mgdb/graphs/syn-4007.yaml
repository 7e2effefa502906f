id: syn-4007
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 480
nodes:
- {id: 0, label: LEG_A, length: 0.19845034065704972, volume: 0.1718342886920271, height: 0.26744374291727374}
- {id: 1, label: LEG_B, length: 0.0559631850024586, volume: 0.02149557060969255, height: 0.02688860435339309}
- {id: 2, label: BODY_LEGS, length: 0.15812679146601355, volume: 0.3781917665450756,
  height: 0.598982785602504}
- {id: 3, label: LEG_A, length: 0.1512506296282404, volume: 0.11099531005732152, height: 0.2538967136150235}
- {id: 4, label: ARM_A, length: 0.20099123872999153, volume: 0.09536216779572694,
  height: 0.7403169014084507}
- {id: 5, label: ARM_B, length: 0.13959406761092755, volume: 0.10304846274101094,
  height: 0.7801592161665647}
- {id: 6, label: HEAD, length: 0.09562374690531847, volume: 0.11907243355914537, height: 0.8934859154929576}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [4, 5]
- [4, 6]
- [5, 6]
