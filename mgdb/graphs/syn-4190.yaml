id: syn-4190
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 570
nodes:
- {id: 0, label: LEG_A, length: 0.24409350452823914, volume: 0.25444328280188183,
  height: 0.36349435231915395}
- {id: 1, label: ARM_B, length: 0.14175690790822257, volume: 0.108337689492943, height: 0.7162671232876714}
- {id: 2, label: BODY, length: 0.08778763125067762, volume: 0.17603240982749607, height: 0.6650256849315067}
- {id: 3, label: LEG_A, length: 0.16365898600206952, volume: 0.187401986408782, height: 0.3900597119775201}
- {id: 4, label: LEG_B, length: 0.1113182355435147, volume: 0.047830632514375325,
  height: 0.08242009132420094}
- {id: 5, label: ARM_A, length: 0.15538422384687464, volume: 0.0976215368531103, height: 0.6819349315068494}
- {id: 6, label: HEAD, length: 0.09600051092040189, volume: 0.1283324621014114, height: 0.8902095084609185}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
