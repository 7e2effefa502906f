id: syn-4270
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 510
nodes:
- {id: 0, label: LEG_B, length: 0.2175842977577757, volume: 0.22309197651663404, height: 0.3176861071597914}
- {id: 1, label: UNLABELED, length: 0.0262721275750487, volume: 0.009915198956294847,
  height: 0.043243243243243246}
- {id: 2, label: LEG_A, length: 0.28291017212337555, volume: 0.2360078277886497, height: 0.2441264794205971}
- {id: 3, label: ARM_B, length: 0.12446581232878497, volume: 0.08140900195694716,
  height: 0.7309582309582312}
- {id: 4, label: BODY, length: 0.01853102176347081, volume: 0.024787997390737115,
  height: 0.7635135135135135}
- {id: 5, label: HEAD, length: 0.09897569524510721, volume: 0.14794520547945206, height: 0.891891891891892}
- {id: 6, label: LOWBODY, length: 0.06928708505646446, volume: 0.16033920417482062,
  height: 0.6614691614691615}
- {id: 7, label: ARM_A, length: 0.16197378814997257, volume: 0.11650358773646444,
  height: 0.7125779625779627}
edges:
- [0, 1]
- [0, 2]
- [0, 6]
- [1, 2]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
