id: syn-4125
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_A, length: 0.17078193646091902, volume: 0.09712814955296667,
  height: 0.8692129629629628}
- {id: 1, label: BODY, length: 0.012413224964671789, volume: 0.011108100785694934,
  height: 0.8593749999999999}
- {id: 2, label: HEAD, length: 0.06815002313879513, volume: 0.11338390680032512, height: 0.9460227272727273}
- {id: 3, label: LOWBODY, length: 0.09004992042569344, volume: 0.2094283392034679,
  height: 0.7529761904761906}
- {id: 4, label: ARM_B, length: 0.1723068319687168, volume: 0.08290436196152805, height: 0.6908482142857142}
- {id: 5, label: LEG_A, length: 0.22926107221805161, volume: 0.24939040910322408,
  height: 0.5108389639639639}
- {id: 6, label: LEG_B, length: 0.2284465361257344, volume: 0.23570848008669737, height: 0.3205605158730157}
- {id: 7, label: UNLABELED, length: 0.028590454697417847, volume: 0.0009482525060959089,
  height: 0.47812499999999997}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 7]
- [5, 6]
