id: syn-1423
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1544641197420305, volume: 0.09816684378320933, height: 0.7126068376068375}
- {id: 1, label: LEG_B, length: 0.2725537443438031, volume: 0.2546493092454835, height: 0.26018099547511314}
- {id: 2, label: BODY, length: 0.0883750192695297, volume: 0.1910201912858661, height: 0.6738782051282051}
- {id: 3, label: HEAD, length: 0.09247929883217076, volume: 0.11676408076514345, height: 0.8966817496229261}
- {id: 4, label: LEG_A, length: 0.2249916225768224, volume: 0.24375664187035068, height: 0.4687304565353346}
- {id: 5, label: ARM_A, length: 0.16713619523564352, volume: 0.09564293304994687,
  height: 0.7005494505494506}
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
