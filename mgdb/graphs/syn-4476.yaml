id: syn-4476
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1275
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1275
nodes:
- {id: 0, label: ARM_A, length: 0.1902506839216952, volume: 0.11967527932960897, height: 0.7378461538461538}
- {id: 1, label: LEG_A, length: 0.2220535812352818, volume: 0.15825768156424586, height: 0.21637717121588085}
- {id: 2, label: BODY_LEGS, length: 0.1394069718424054, volume: 0.31031773743016766,
  height: 0.5923076923076922}
- {id: 3, label: BODY, length: 0.020930264812268517, volume: 0.010038407821229053,
  height: 0.7555555555555554}
- {id: 4, label: HEAD, length: 0.10779779388400706, volume: 0.15363128491620115, height: 0.8916239316239316}
- {id: 5, label: LEG_B, length: 0.1970961160993394, volume: 0.1525837988826816, height: 0.23076923076923075}
- {id: 6, label: ARM_B, length: 0.12246458820500244, volume: 0.09549581005586594,
  height: 0.7197586726998491}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
