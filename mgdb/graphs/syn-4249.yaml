id: syn-4249
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_B, length: 0.16784894724631963, volume: 0.08671113391482811,
  height: 0.7756410256410255}
- {id: 1, label: BODY, length: 0.02492941044170307, volume: 0.02988712160082093, height: 0.7981981981981983}
- {id: 2, label: HEAD, length: 0.06740585697367207, volume: 0.11287839917906618, height: 0.9182259182259181}
- {id: 3, label: LOWBODY, length: 0.09248531096377398, volume: 0.24166239096972805,
  height: 0.6554054054054054}
- {id: 4, label: ARM_A, length: 0.19294586476838158, volume: 0.11313494099538225,
  height: 0.8154560810810811}
- {id: 5, label: LEG_B, length: 0.23859277575766102, volume: 0.20330938943047716,
  height: 0.24089306698002338}
- {id: 6, label: LEG_A, length: 0.21579183384848863, volume: 0.2124166239096973, height: 0.3847597597597599}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
